# The paper's two sites, the registrar and a monitor, each in its own container on one bridge
# network (multicast discovery over UDP). From the repository root, with Compose v1 or v2:
#   docker-compose -p radreg -f deploy/docker/compose.yaml up --build
#   docker compose -p radreg -f deploy/docker/compose.yaml up --build
# No top-level `name:` (docker-compose v1 rejects it): the project name is the -p option.
# The image is built with the host's network (apt in the build stage; no NAT needed).
# The registrar keeps its checkpoint in the volume registrar-state, so a registrar container
# killed and started again goes on from it. tests/compose/compose.sh runs this topology, plain
# and with DDS-Security (compose-secure.yaml on top of this file).
x-radreg: &radreg
  build: {context: ../.., dockerfile: deploy/docker/Dockerfile, network: host}
  image: radreg:latest
  environment: {RADREG_DDS_TRANSPORT: udp, RADREG_DOMAIN: "0"}
  networks: [radar]
  init: true
  stop_signal: SIGTERM
  stop_grace_period: 10s

services:
  registrar:
    <<: *radreg
    command: [radreg-registrar, --config, /etc/radreg/config/registrar.yaml,
              --checkpoint, /var/lib/radreg/state/registrar.ckpt]
    volumes: [registrar-state:/var/lib/radreg/state]
  site-a:
    <<: *radreg
    command: [radreg-site, --config, /etc/radreg/config/site-a.yaml, --speed, "3.5"]
    depends_on: {registrar: {condition: service_started}}
  site-b:
    <<: *radreg
    command: [radreg-site, --config, /etc/radreg/config/site-b.yaml, --speed, "3.5"]
    depends_on: {registrar: {condition: service_started}}
  monitor:
    <<: *radreg
    command: [radreg-monitor, --every, "5"]
    tty: true
    depends_on: {registrar: {condition: service_started}}

networks:
  radar: {driver: bridge}

volumes:
  registrar-state: {}
