# radreg on Debian 12: one image with every radreg executable (registrar, site, monitor, sim),
# built in one stage and run from a second that holds only their runtime libraries.
# From the repository root (debian:12 missing? deploy/docker/make-base-image.sh):
#   docker build --network host -f deploy/docker/Dockerfile -t radreg .
FROM debian:12 AS build
WORKDIR /src
# The packages first, in a layer of their own: a change of the sources does not fetch them again.
COPY deploy/install-deps.sh deploy/
RUN bash deploy/install-deps.sh build
COPY . .
# RADREG_PREBUILT=1: the executables come from prebuilt/ in the build context instead (the
# compose test's, from the release build it has just tested on this same Debian 12); the rest
# of the image is the same.
ARG RADREG_PREBUILT=
RUN if [ -n "$RADREG_PREBUILT" ]; then \
      install -D -t build/release/bin prebuilt/radreg-registrar prebuilt/radreg-site \
        prebuilt/radreg-monitor prebuilt/radreg-sim; \
    else \
      cmake --preset release \
      && cmake --build --preset release \
           --target radreg-registrar radreg-site radreg-monitor radreg-sim; \
    fi
# The runtime stage installs exactly the Debian packages that own the libraries the
# executables load, as the dynamic linker resolves them here.
RUN set -e; cd build/release/bin; \
    for b in radreg-registrar radreg-site radreg-monitor radreg-sim; do ldd "$b"; done \
      | awk '/=> \// {print $3}' | sort -u > /tmp/libs; \
    while read -r lib; do \
      dpkg -S "$lib" 2>/dev/null || dpkg -S "$(readlink -f "$lib")" 2>/dev/null \
        || dpkg -S "/usr$lib" 2>/dev/null || { echo "no package owns $lib" >&2; exit 1; }; \
    done < /tmp/libs | cut -d: -f1 | sort -u > /runtime-packages; \
    cat /runtime-packages

FROM debian:12
COPY --from=build /runtime-packages /usr/share/radreg/runtime-packages
RUN apt-get update -qq \
 && xargs -a /usr/share/radreg/runtime-packages apt-get install -y -qq --no-install-recommends \
 && apt-get install -y -qq --no-install-recommends openssl \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --home-dir /var/lib/radreg --create-home radreg \
 && install -d -o radreg -g radreg /var/lib/radreg/state
COPY --from=build /src/build/release/bin/radreg-registrar /src/build/release/bin/radreg-site \
     /src/build/release/bin/radreg-monitor /src/build/release/bin/radreg-sim /usr/local/bin/
COPY deploy/config /etc/radreg/config
COPY deploy/scenarios /etc/radreg/scenarios
COPY deploy/qos /etc/radreg/qos
# The compose topology's DDS-Security (compose-secure.yaml): its identities container runs
# make-identities.sh, which runs make-pki.sh (openssl, above) with radreg's topic table.
COPY deploy/security/make-pki.sh /usr/local/share/radreg/deploy/security/
COPY deploy/docker/make-identities.sh /usr/local/share/radreg/deploy/docker/
COPY idl/topics.txt /usr/local/share/radreg/idl/
# Containers share no /dev/shm: talk UDP. Domain 0 unless RADREG_DOMAIN says otherwise.
ENV RADREG_DDS_TRANSPORT=udp RADREG_DOMAIN=0
USER radreg
WORKDIR /var/lib/radreg
# Healthy when a registrar answers on the domain from here: its radreg/status reaches this
# container (for the registrar's own container, that it runs and publishes).
HEALTHCHECK --interval=30s --timeout=15s --start-period=20s --retries=3 \
  CMD radreg-monitor --domain "$RADREG_DOMAIN" --once --json --status --timeout 10 >/dev/null
ENTRYPOINT []
