# The paper's two sites, the registrar and a monitor, each in its own container on one bridge
# network (multicast discovery over UDP). From the repository root, with Compose v2 or v1:
#   docker compose -p radreg -f deploy/docker/compose.yaml up --build
#   docker-compose -p radreg -f deploy/docker/compose.yaml up --build
# No top-level `name:` (docker-compose v1 rejects it): the project name is the -p option.
# The integration test tests/integration/netns.sh runs this topology with network namespaces.
x-radreg: &radreg
  build: {context: ../.., dockerfile: deploy/docker/Dockerfile}
  image: radreg:latest
  environment: {RADREG_DDS_TRANSPORT: udp}
  networks: [radar]
  init: true
  stop_signal: SIGINT
  stop_grace_period: 5s

services:
  registrar:
    <<: *radreg
    command: [radreg-registrar, --config, /etc/radreg/config/registrar.yaml]
  site-a:
    <<: *radreg
    command: [radreg-site, --config, /etc/radreg/config/site-a.yaml, --speed, "3.5"]
    depends_on: [registrar]
  site-b:
    <<: *radreg
    command: [radreg-site, --config, /etc/radreg/config/site-b.yaml, --speed, "3.5"]
    depends_on: [registrar]
  monitor:
    <<: *radreg
    command: [radreg-monitor, --every, "5"]
    tty: true
    depends_on: [registrar]

networks:
  radar: {driver: bridge}
