# Sourced by the DDS-Security test and benchmark (needs TOP set, and a `fail` function):
# configs of the paper's topology, plain and with an identity of a make-pki.sh PKI.

# plain_topology_configs DIR LINGER_S: DIR/plain-{a,b}.yaml (the sites, their scenario path made
# absolute, linger_s as given) and DIR/plain-registrar.yaml (the test registrar with a dds:
# section for with_security to fill).
plain_topology_configs() {
  local dir=$1 linger=$2 s
  for s in a b; do
    sed "s|^  scenario: \.\./|  scenario: $TOP/deploy/|; s|^  linger_s: .*|  linger_s: $linger|" \
      "$TOP/deploy/config/site-$s.yaml" >"$dir/plain-$s.yaml"
  done
  { echo "dds:"; cat "$TOP/tests/fixtures/registrar-relinearized.yaml"; } >"$dir/plain-registrar.yaml"
}

# with_security IN OUT IDENTITY PKI: the config IN with a dds.security section for IDENTITY of
# PKI (its revocation list included).
with_security() {
  local p=$4
  sed "/^dds:/a\\  security: {identity_ca: $p/identity_ca.pem, certificate: $p/$3/cert.pem, private_key: $p/$3/key.pem, permissions_ca: $p/permissions_ca.pem, governance: $p/governance.p7s, permissions: $p/$3/permissions.p7s, identity_crl: $p/identity_crl.pem}" \
    "$1" >"$2"
  grep -q "^  security: {identity_ca: $p/" "$2" || fail "could not derive $2"
}
