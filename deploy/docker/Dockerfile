# radreg services on Debian 12. Build from the repository root:
#   docker build -f deploy/docker/Dockerfile -t radreg .
FROM debian:12 AS build
WORKDIR /src
COPY . .
RUN bash deploy/install-deps.sh \
 && cmake --preset release \
 && cmake --build --preset release --target radreg-registrar radreg-site radreg-monitor radreg-sim

FROM debian:12
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends libfastrtps2.9 libyaml-cpp0.7 libspdlog1.10 \
      libgeographiclib23 libfmt9 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/release/bin/ /usr/local/bin/
COPY deploy/config /etc/radreg/config
COPY deploy/scenarios /etc/radreg/scenarios
COPY deploy/qos /etc/radreg/qos
# Containers share no /dev/shm: talk UDP.
ENV RADREG_DDS_TRANSPORT=udp
ENTRYPOINT []
