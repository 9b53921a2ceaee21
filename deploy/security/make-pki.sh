#!/usr/bin/env bash
# Makes a demo public-key infrastructure for radreg's DDS-Security (Fast DDS builtin plugins
# PKI-DH, Access-Permissions, AES-GCM-GMAC) with openssl:
#   OUT/identity_ca.pem     the CA that signs every process's identity certificate
#   OUT/permissions_ca.pem  the CA that signs the governance and every permissions file
#   OUT/governance.p7s      the domain's rules, signed: only authenticated participants join;
#                           discovery, liveliness and every radreg/* submessage and payload are
#                           encrypted (AES-GCM), each with its own key per writer
#   OUT/NAME/cert.pem, key.pem, permissions.p7s   one identity per process
#   OUT/identity_crl.pem    the identities revoked (--revoke NAME), valid a year: reissue it
#   OUT/ca/                 the CAs' private keys and openssl databases: keep them off the hosts
# An identity is ROLE:NAME (site, registrar or display); the role fixes what its permissions
# allow, as idl/topics.txt says (its "written by" and "read by" columns), everything else denied:
#   site       publishes radreg/sites, radreg/plots and radreg/plot_batches, reads nothing
#   registrar  reads the sites' topics and radreg/status (its peers', for failover), publishes
#              radreg/bias, radreg/target_bias and radreg/status; as a shard or fusion node
#              (--shard, --fuse) publishes and reads radreg/information and radreg/fused_state
#   display    reads radreg/sites, radreg/bias, radreg/target_bias and radreg/status
# Run again on the same OUT: the CAs and existing identities are kept, new ones are added.
set -euo pipefail
topics_table=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/idl/topics.txt

usage() {
  cat <<EOF
usage: $(basename "$0") [options] OUT_DIR [ROLE:NAME ...]
  ROLE is site, registrar or display; default identities:
    registrar:registrar registrar:registrar-2 site:A site:B site:C display:display
options:
  --domains MIN-MAX        DDS domains the governance and permissions cover (default 0-232)
  --days N                 validity of new identity certificates and permissions (default 365)
  --not-before YYYYMMDDHHMMSSZ, --not-after YYYYMMDDHHMMSSZ
                           explicit validity of new identity certificates (e.g. to test expiry)
  --organisation TEXT      O= of every subject (default "radreg demo")
  --revoke NAME            revoke NAME's identity certificate and reissue identity_crl.pem
  --crl                    reissue identity_crl.pem (it is valid for a year)
  --rtps-protection KIND   ENCRYPT (default), SIGN or NONE: protection of whole RTPS messages
                           (their headers and GUIDs too) on top of the submessages'. Fast DDS
                           2.9.1 aborts when a protected message fills up; radreg's participants
                           pace their writers under such a governance so that none does
                           (docs/security.md)
  -h, --help               this text
EOF
}

domains=0-232 days=365 not_before= not_after= org="radreg demo" out= rtps_protection=ENCRYPT
ids=() revoke=() crl=0
while [ $# -gt 0 ]; do
  case $1 in
    --domains) domains=$2; shift 2 ;;
    --days) days=$2; shift 2 ;;
    --not-before) not_before=$2; shift 2 ;;
    --not-after) not_after=$2; shift 2 ;;
    --organisation) org=$2; shift 2 ;;
    --rtps-protection) rtps_protection=$2; shift 2 ;;
    --revoke) revoke+=("$2"); shift 2 ;;
    --crl) crl=1; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "make-pki.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) if [ -z "$out" ]; then out=$1; else ids+=("$1"); fi; shift ;;
  esac
done
[ -n "$out" ] || { usage >&2; exit 2; }
[ ${#ids[@]} -gt 0 ] || [ ${#revoke[@]} -gt 0 ] || [ $crl -eq 1 ] || ids=(registrar:registrar registrar:registrar-2 site:A site:B site:C display:display)
[[ $domains =~ ^([0-9]+)-([0-9]+)$ ]] && [ "${BASH_REMATCH[1]}" -le "${BASH_REMATCH[2]}" ] &&
  [ "${BASH_REMATCH[2]}" -le 232 ] ||
  { echo "make-pki.sh: --domains $domains: want MIN-MAX within 0-232" >&2; exit 2; }
dmin=${BASH_REMATCH[1]} dmax=${BASH_REMATCH[2]}
[[ $rtps_protection =~ ^(NONE|SIGN|ENCRYPT)$ ]] ||
  { echo "make-pki.sh: --rtps-protection $rtps_protection: want NONE, SIGN or ENCRYPT" >&2; exit 2; }
[[ $days =~ ^[1-9][0-9]*$ ]] || { echo "make-pki.sh: --days $days: want a positive integer" >&2; exit 2; }
for d in "$not_before" "$not_after"; do
  [ -z "$d" ] || [[ $d =~ ^[0-9]{14}Z$ ]] ||
    { echo "make-pki.sh: date $d: want YYYYMMDDHHMMSSZ (UTC)" >&2; exit 2; }
done
command -v openssl >/dev/null || { echo "make-pki.sh: openssl is not installed (apt install openssl)" >&2; exit 1; }

mkdir -p "$out/ca"
out=$(cd "$out" && pwd)
umask 077

# A CA: an EC P-256 key (what PKI-DH signs with), a self-signed certificate and the database
# `openssl ca` keeps of what it signed (serials, for revocation lists).
make_ca() {  # make_ca NAME CN
  local name=$1 cn=$2 dir=$out/ca/$1
  [ -f "$out/$name.pem" ] && return 0
  mkdir -p "$dir"
  : >"$dir/index.txt"
  openssl rand -hex 16 >"$dir/serial"
  echo 01 >"$dir/crlnumber"
  cat >"$dir/openssl.cnf" <<EOF
[ca]
default_ca = this
[this]
dir = $dir
database = \$dir/index.txt
serial = \$dir/serial
crlnumber = \$dir/crlnumber
default_crl_days = 365
new_certs_dir = \$dir
certificate = $out/$name.pem
private_key = \$dir/key.pem
default_md = sha256
policy = any
unique_subject = no
copy_extensions = none
x509_extensions = identity
[any]
organizationName = supplied
organizationalUnitName = optional
commonName = supplied
[identity]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
[req]
distinguished_name = dn
[dn]
[ca_ext]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
EOF
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  openssl req -new -x509 -key "$dir/key.pem" -subj "/O=$org/CN=$cn" -days 3650 -sha256 \
    -config "$dir/openssl.cnf" -extensions ca_ext -out "$out/$name.pem"
  echo "made $name: $(openssl x509 -in "$out/$name.pem" -noout -subject -nameopt RFC2253)"
}
make_ca identity_ca "radreg identity CA"
make_ca permissions_ca "radreg permissions CA"

sign() {  # sign XML P7S: S/MIME signature by the permissions CA, the form Fast DDS reads
  openssl smime -sign -in "$1" -text -out "$2" -signer "$out/permissions_ca.pem" \
    -inkey "$out/ca/permissions_ca/key.pem"
}

domains_xml="<domains><id_range><min>$dmin</min><max>$dmax</max></id_range></domains>"
if [ ! -f "$out/governance.p7s" ]; then
  cat >"$out/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- radreg's domain rules: strangers do not join; everything on radreg/* is encrypted. -->
<!-- rtps_protection_kind $rtps_protection: whole RTPS messages (make-pki.sh --rtps-protection).
     Submessages and payloads are encrypted either way. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains_xml
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>$rtps_protection</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>radreg/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  sign "$out/governance.xml" "$out/governance.p7s"
  echo "made governance.p7s (domains $domains, RTPS protection $rtps_protection)"
fi

[ -f "$topics_table" ] || { echo "make-pki.sh: no topic table at $topics_table" >&2; exit 1; }
topics_of() {  # topics_of ROLE COLUMN: the topics whose column 3 (written by) or 4 (read by) has ROLE
  awk -v role="$1" -v col="$2" '!/^#/ && NF == 4 {
    n = split($col, roles, ","); for (i = 1; i <= n; i++) if (roles[i] == role) print $1 }' "$topics_table"
}
topics_xml() {  # topics_xml TOPIC...
  local t
  printf '<topics>'
  for t in "$@"; do printf '<topic>%s</topic>' "$t"; done
  printf '</topics>'
}

for id in "${ids[@]}"; do
  [[ $id =~ ^(site|registrar|display):([A-Za-z0-9_.-]+)$ ]] ||
    { echo "make-pki.sh: identity $id: want ROLE:NAME, ROLE one of site, registrar, display" >&2; exit 2; }
  role=${BASH_REMATCH[1]} name=${BASH_REMATCH[2]} dir=$out/${BASH_REMATCH[2]}
  if [ -f "$dir/permissions.p7s" ]; then
    echo "kept $name ($(cat "$dir/role"))"
    continue
  fi
  mkdir -p "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  openssl req -new -key "$dir/key.pem" -subj "/O=$org/OU=$role/CN=$name" -out "$dir/cert.csr"
  validity=(-days "$days")
  [ -z "$not_before" ] || validity+=(-startdate "$not_before")
  [ -z "$not_after" ] || validity+=(-enddate "$not_after")
  openssl ca -batch -notext -config "$out/ca/identity_ca/openssl.cnf" "${validity[@]}" \
    -in "$dir/cert.csr" -out "$dir/cert.pem" 2>/dev/null ||
    { echo "make-pki.sh: openssl ca could not sign $name's certificate" >&2; exit 1; }
  rm -f "$dir/cert.csr"
  # The subject exactly as Fast DDS compares it: RFC 2253 order (CN first).
  subject=$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  # The grant is valid while the certificate is.
  from=$(date -u -d "$(openssl x509 -in "$dir/cert.pem" -noout -startdate | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S)
  to=$(date -u -d "$(openssl x509 -in "$dir/cert.pem" -noout -enddate | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S)
  mapfile -t writes < <(topics_of "$role" 3)
  mapfile -t reads < <(topics_of "$role" 4)
  rules=""
  [ ${#writes[@]} -eq 0 ] || rules="<publish>$(topics_xml "${writes[@]}")</publish>"
  [ ${#reads[@]} -eq 0 ] || rules="$rules
        <subscribe>$(topics_xml "${reads[@]}")</subscribe>"
  cat >"$dir/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- What $name ($role) may do on radreg's domains; everything else is denied. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$role-$name">
      <subject_name>$subject</subject_name>
      <validity><not_before>$from</not_before><not_after>$to</not_after></validity>
      <allow_rule>
        $domains_xml
        $rules
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  echo "$role" >"$dir/role"
  chmod 644 "$dir/cert.pem" "$dir/permissions.p7s" "$dir/permissions.xml" "$dir/role"
  echo "made $name ($role): $subject, valid $from to $to"
done
# Revocations, then the list every process may load (dds.security.identity_crl).
identity_cnf=$out/ca/identity_ca/openssl.cnf
for name in "${revoke[@]}"; do
  [ -f "$out/$name/cert.pem" ] || { echo "make-pki.sh: --revoke $name: no $out/$name/cert.pem" >&2; exit 2; }
  openssl ca -batch -config "$identity_cnf" -revoke "$out/$name/cert.pem" 2>/dev/null ||
    { echo "make-pki.sh: openssl ca could not revoke $name (revoked already?)" >&2; exit 1; }
  echo "revoked $name"
done
if [ ! -f "$out/identity_crl.pem" ] || [ ${#revoke[@]} -gt 0 ] || [ $crl -eq 1 ]; then
  [ -f "$out/ca/identity_ca/crlnumber" ] || echo 01 >"$out/ca/identity_ca/crlnumber"
  openssl ca -batch -config "$identity_cnf" -gencrl -crldays 365 -out "$out/identity_crl.pem" 2>/dev/null ||
    { echo "make-pki.sh: openssl ca could not issue the revocation list" >&2; exit 1; }
  echo "issued identity_crl.pem ($(grep -c . "$out/ca/identity_ca/index.txt" | tr -d '\n') identities signed, $(grep -c '^R' "$out/ca/identity_ca/index.txt" | tr -d '\n') revoked)"
fi
chmod 644 "$out"/*.pem "$out"/governance.*
