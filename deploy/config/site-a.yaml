# radreg-site configuration (schema version 1) for site A of the paper's scenario: it publishes
# A's plots of Monte Carlo run `run` of deploy/scenarios/zhang2013.yaml, which
#   radreg-sim --scenario deploy/scenarios/zhang2013.yaml --seed 20130205 --runs 1 --dump
# reproduces (run 0; for run r use --runs r+1 and read run r).
version: 1

dds:
  domain: 0                  # DDS domain id, 0..232 (--domain overrides)
  # transport: shm+udp       # or udp: no shared memory (containers; env RADREG_DDS_TRANSPORT)
  # shm_segment_mb: 16       # shared-memory segment; Fast DDS's 512 KiB drops plot bursts
  # shm_port_queue: 8192     # shared-memory port queue, messages
  # qos_profiles: ../qos/radreg-qos.xml
  # security:                # DDS-Security (docs/security.md); every file relative to this one, e.g.
  #                           # as run-demo.sh --secure makes them (make-pki.sh build/demo/pki)
  #   identity_ca: ../../build/demo/pki/identity_ca.pem
  #   certificate: ../../build/demo/pki/A/cert.pem
  #   private_key: ../../build/demo/pki/A/key.pem
  #   permissions_ca: ../../build/demo/pki/permissions_ca.pem
  #   governance: ../../build/demo/pki/governance.p7s
  #   permissions: ../../build/demo/pki/A/permissions.p7s
  #   identity_crl: ../../build/demo/pki/identity_crl.pem   # optional

site:
  id: A                      # must be a site of the scenario (or have a descriptor below)
  source: scenario           # scenario: generate this site's plots of one Monte Carlo run;
                             # csv: replay a plots.csv written by radreg-sim --dump
  scenario: ../scenarios/zhang2013.yaml   # relative to this file
  run: 0                     # Monte Carlo run (--run overrides)
  # seed: 20130205           # default: the scenario's seed
  # csv: plots.csv           # with source: csv (rows of this site and run are replayed)
  # descriptor:              # with source: csv and no scenario: where the site is
  #   {lat_deg: 68.92, lon_deg: -137.25, height_m: 50.93, sigma_range_m: 400,
  #    sigma_azimuth_deg: 0.1, sigma_elevation_deg: 0.1,
  #    scan_period_s: 1}        # the radar's scan period (optional; the registrar aligns to the fastest)
  speed: 1                   # times real time, or max (--speed overrides)
  history_depth: 100000      # plots kept for a registrar that joins or reconnects late:
                             # depth >= plot rate x the longest registrar absence to bridge
                             # (the paper's site: 4 plots/s, so 100000 covers ~7 hours)
  # batch:                   # plots per DDS sample (docs/service.md); max_plots 1 (the
  #   max_plots: 256         # default): each plot a Plot on radreg/plots; more: batches on
  #   max_delay_ms: 20       # radreg/plot_batches, leaving full or this long after their first
                             # plot. --batch N overrides max_plots
  linger_s: 30               # after the last plot: wait this long for the registrar to
                             # acknowledge every plot, then exit (1 if it did not)
