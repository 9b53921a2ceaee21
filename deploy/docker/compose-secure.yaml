# compose.yaml with DDS-Security (docs/security.md), on top of it:
#   docker-compose -p radreg -f deploy/docker/compose.yaml -f deploy/docker/compose-secure.yaml up
# At the topology's start the `identities` container makes one PKI (make-identities.sh,
# make-pki.sh) and gives each container its own identity in a volume only that container (and
# itself) mounts, read-only there: the registrar, sites A and B, the monitor (a display). The
# CAs' keys stay in the volume pki-ca, which no service mounts. Governance and permissions as
# make-pki.sh makes them: whole RTPS messages encrypted, each role allowed its topics alone
# (idl/topics.txt). A container on the network without an identity gets nothing.
# A site's healthcheck is off: its identity may read no topic, so a registrar's status cannot
# reach it; the registrar's reads radreg/status with its own identity (health.yaml).
x-identity: &identity
  depends_on:
    registrar: {condition: service_started}
    identities: {condition: service_completed_successfully}

services:
  identities:
    image: radreg:latest
    user: root
    network_mode: none
    command: [/usr/local/share/radreg/deploy/docker/make-identities.sh, /pki]
    volumes:
      - pki-ca:/pki/ca
      - pki-registrar:/pki/registrar
      - pki-site-a:/pki/site-a
      - pki-site-b:/pki/site-b
      - pki-monitor:/pki/monitor
    healthcheck: {disable: true}
  registrar:
    command: [radreg-registrar, --config, /var/lib/radreg/identity/config.yaml,
              --checkpoint, /var/lib/radreg/state/registrar.ckpt]
    volumes:
      - registrar-state:/var/lib/radreg/state
      - pki-registrar:/var/lib/radreg/identity:ro
    depends_on:
      identities: {condition: service_completed_successfully}
    healthcheck:
      test: [CMD, radreg-monitor, --config, /var/lib/radreg/identity/health.yaml, --once,
             --json, --status, --timeout, "10"]
  site-a:
    <<: *identity
    command: [radreg-site, --config, /var/lib/radreg/identity/config.yaml, --speed, "3.5"]
    volumes: [pki-site-a:/var/lib/radreg/identity:ro]
    healthcheck: {disable: true}
  site-b:
    <<: *identity
    command: [radreg-site, --config, /var/lib/radreg/identity/config.yaml, --speed, "3.5"]
    volumes: [pki-site-b:/var/lib/radreg/identity:ro]
    healthcheck: {disable: true}
  monitor:
    <<: *identity
    command: [radreg-monitor, --config, /var/lib/radreg/identity/config.yaml, --every, "5"]
    volumes: [pki-monitor:/var/lib/radreg/identity:ro]
    healthcheck:
      test: [CMD, radreg-monitor, --config, /var/lib/radreg/identity/config.yaml, --once,
             --json, --status, --timeout, "10"]

volumes:
  pki-ca: {}
  pki-registrar: {}
  pki-site-a: {}
  pki-site-b: {}
  pki-monitor: {}
