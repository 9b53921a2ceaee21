# radreg-web configuration (schema version 1). Every key is optional, and so is the file; the
# values shown are the defaults. Units: SI; durations in seconds.
version: 1

dds:
  domain: 0                  # DDS domain id, 0..232 (--domain overrides)
  # transport, shm_segment_mb, shm_port_queue, qos_profiles, security: as in registrar.yaml
  # (a display identity: make-pki.sh display:NAME)

web:
  listen: 127.0.0.1:8080     # ADDRESS:PORT of the HTTP server (--listen overrides); it serves
                             # only reads: the page, /api/bias, /api/history, /api/overview,
                             # /api/events (Server-Sent Events) and /metrics (Prometheus)
  history_epochs: 3600       # estimates kept for /api/history and the page's charts
  no_data_after_s: 5         # the page shows "no data for N s" when no estimate came this long
  coverage_radius_km: 250    # the circle drawn around each site on the map
  max_streams: 32            # live pages served at once; one more gets 503 (each holds a thread)
  javascript_dir: /usr/share/javascript   # Debian's libjs-chart.js and libjs-leaflet, served
                             # under /js/ (no CDN: operational networks have no internet)
  # HTTPS and tokens (docs/service.md); both off by default. Listening beyond loopback without
  # both logs a warning.
  # tls: {certificate: web.pem, key: web.key}   # PEM, relative to this file
  # auth: {tokens_file: tokens.txt}             # one token per line; every path but /healthz
  #                                             # wants one (Bearer, or Basic's password)
