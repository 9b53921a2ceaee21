# Seed: a registrar config with every service section, DDS-Security included (the files need
# not exist: the fuzzer is after the readers, not a participant).
version: 1
dds:
  domain: 7
  transport: udp
  shm_segment_mb: 8
  security: {identity_ca: pki/identity_ca.pem, certificate: pki/registrar/cert.pem,
             private_key: pki/registrar/key.pem, permissions_ca: pki/permissions_ca.pem,
             governance: pki/governance.p7s, permissions: pki/registrar/permissions.p7s,
             identity_crl: pki/identity_crl.pem}
registrar:
  id: r1
  rank: 1
  failover_timeout_s: 3
  expected_sites: [A, B]
  checkpoint: {file: state.ckpt, period_s: 10}
engine: {estimator: relinearized, workers: 2, epoch_s: 1}
publish: {bias_period_s: 1, change_fraction: 0.25, status_period_s: 1}
