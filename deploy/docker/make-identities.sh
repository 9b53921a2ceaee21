#!/usr/bin/env bash
# The compose topology's DDS-Security (compose-secure.yaml), run once by its `identities`
# container at the topology's start: one PKI (deploy/security/make-pki.sh) whose CA keys stay in
# ROOT/ca, and for each container ROOT/CONTAINER (a volume only that container and this one
# mount) its own identity (certificate, key, permissions), the CAs' certificates, the governance,
# the revocation list and its config: the image's plain config with a dds.security section that
# names those files. Run again on the same volumes, it keeps the PKI and writes the configs again.
#   make-identities.sh ROOT
set -euo pipefail
root=${1:?usage: make-identities.sh ROOT}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
config=${RADREG_CONFIG_DIR:-/etc/radreg/config}
owner=${RADREG_IDENTITY_OWNER:-10001:10001}  # the image's radreg user
"$here/../security/make-pki.sh" "$root/ca" registrar:registrar site:A site:B display:monitor

# identity CONTAINER NAME PLAIN_CONFIG [HEALTH]: ROOT/CONTAINER for NAME's identity, its config
# made from PLAIN_CONFIG ("-": a dds: section alone), and with HEALTH a health.yaml (the dds:
# section alone) for the container's healthcheck.
identity() {
  local container=$1 name=$2 plain=$3 health=${4:-} dir=$root/$1 f
  [ -d "$dir" ] || { echo "make-identities.sh: no $dir (the container's volume)" >&2; exit 1; }
  find "$dir" -mindepth 1 -delete
  for f in identity_ca.pem permissions_ca.pem governance.p7s identity_crl.pem; do
    cp "$root/ca/$f" "$dir/"
  done
  for f in cert.pem key.pem permissions.p7s; do cp "$root/ca/$name/$f" "$dir/"; done
  local security="  security: {identity_ca: identity_ca.pem, certificate: cert.pem, private_key: key.pem, permissions_ca: permissions_ca.pem, governance: governance.p7s, permissions: permissions.p7s, identity_crl: identity_crl.pem}"
  if [ "$plain" = - ]; then
    printf 'version: 1\ndds:\n%s\n' "$security" >"$dir/config.yaml"
  else
    # The plain config's paths are relative to it: the scenario's made absolute.
    sed "s|^  scenario: \.\./|  scenario: $(dirname "$config")/|; /^dds:/a\\
$security" "$config/$plain" >"$dir/config.yaml"
  fi
  grep -q "^  security: {identity_ca: identity_ca.pem" "$dir/config.yaml" ||
    { echo "make-identities.sh: could not derive $dir/config.yaml from $plain" >&2; exit 1; }
  [ -z "$health" ] || printf 'version: 1\ndds:\n%s\n' "$security" >"$dir/health.yaml"
  chown -R "$owner" "$dir"
  chmod 600 "$dir/key.pem"
  echo "made $dir: $name's identity, config.yaml${health:+ and health.yaml}"
}

identity registrar registrar registrar.yaml health
identity site-a A site-a.yaml
identity site-b B site-b.yaml
identity monitor monitor -
