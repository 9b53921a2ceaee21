# radreg-registrar configuration (schema version 1). Every key is optional; the values shown
# are the defaults unless marked "(example)". Units: SI, radians; durations in seconds.
version: 1

dds:
  domain: 0                  # DDS domain id, 0..232 (--domain overrides)
  # transport: shm+udp       # or udp: no shared memory (containers; env RADREG_DDS_TRANSPORT)
  # shm_segment_mb: 16       # shared-memory segment; Fast DDS's 512 KiB drops plot bursts
  # shm_port_queue: 8192     # shared-memory port queue, messages
  # qos_profiles: ../qos/radreg-qos.xml   # Fast DDS XML profiles overriding the code's QoS;
  #                                       # relative to this file. Default: none, or the file
  #                                       # named by FASTRTPS_DEFAULT_PROFILES_FILE.
  # security:                # DDS-Security (docs/security.md); every file relative to this one, e.g.
  #                           # as run-demo.sh --secure makes them (make-pki.sh build/demo/pki)
  #   identity_ca: ../../build/demo/pki/identity_ca.pem
  #   certificate: ../../build/demo/pki/registrar/cert.pem
  #   private_key: ../../build/demo/pki/registrar/key.pem
  #   permissions_ca: ../../build/demo/pki/permissions_ca.pem
  #   governance: ../../build/demo/pki/governance.p7s
  #   permissions: ../../build/demo/pki/registrar/permissions.p7s
  #   identity_crl: ../../build/demo/pki/identity_crl.pem   # optional

registrar:
  id: registrar              # registrar_id in radreg/bias and radreg/status (--id overrides)
  rank: 0                    # failover: of the registrars alive on the domain (of the fusion
                             # nodes, with --fuse N), the one of lowest rank (then id) publishes
                             # radreg/bias; the others compute the same estimate and stand by
                             # (--rank overrides). A fusion node stands by for failover_timeout_s
                             # at its start
  failover_timeout_s: 3      # a better-ranked registrar not heard from on radreg/status for this
                             # long is gone; must exceed publish.status_period_s
  expected_sites: [A, B]     # (example) plots are held until these sites have announced
                             # themselves, so no site's first plots are lost; default: none
  startup_wait_s: 10         # ...or until this long after the first plot
  unknown_site_wait_s: 5     # a plot of an unannounced site waits this long, then is rejected
                             # as unknown_site
  idle_flush_s: 2            # no plot for this long: close every open epoch (end of a replay);
                             # 0 = never
  plot_reader_depth: 100000  # plots the reader may hold before it pushes back on the sites
  batch_reader_depth: 1024   # PlotBatch samples (radreg/plot_batches) the reader may hold
                             # before it pushes back on the sites; up to 4096 plots each
  # checkpoint:              # the engine's whole state, written atomically every period_s and
  #   file: radreg.ckpt      # at a stop, restored at start (relative to this file; --checkpoint
  #   period_s: 10           # overrides the file). Off when absent (the default). A fusion node
  #                          # (--fuse N) checkpoints its fusion too. docs/operations.md.
  shards:                    # registrars in shards (--shard I/N, --fuse N; docs/operations.md), else unused
    state_history: 64        # epochs of parts and fused states their writers keep for a shard
                             # or fusion node that restarts: above checkpoint period / epoch
    missing_report_s: 5      # an epoch held this long for a missing shard's part (or a shard
                             # waiting this long for a fused state) is logged and in health

engine:
  estimator: relinearized    # relinearized (default) or paper (the method exactly as printed)
  workers: 0                 # engine worker threads; 0 = on the engine thread. The estimate is
                             # the same for every value; for two-site co-observations on a few
                             # cores, 0 is the fastest (docs/measurements.md).
  epoch_s: 1                 # event-time window; its co-observations are applied together
  epoch_offset_s: -0.5       # (example) epoch e covers [offset + e*epoch, offset + (e+1)*epoch):
                             # -0.5 centres the epochs on whole seconds, as radreg-sim does for
                             # a 1 s scenario. Default 0.
  pairing_tolerance_s: 0.1   # (example) with alignment off: plots of one target from different
                             # sites this close in time are one co-observation, as if
                             # simultaneous. Default 0.05. Must be < epoch_s.
  allowed_lateness_s: 0      # how far behind the slowest active site a plot may be
  site_timeout_s: 30         # a site from which no plot arrived for this long (wall clock)
                             # stops holding epochs open, until its next plot; 0 = never
  max_time_jump_s: 3600      # a plot this far from the newest stamp is rejected (time_jump)
  target_timeout_s: 300      # a target without a plot for this long (event time) is evicted:
                             # its information stays in the estimate, its memory is freed; a
                             # later plot of it starts a new target. 0 = never; else > epoch_s
  debias_conversion: true    # correct each radar plot's point by the second-order mean of eq.
                             # 3's residual: angle noise makes a plot compared along its measured
                             # direction come out short (0.19 m at 100 km for 0.05 deg / 0.1 deg),
                             # which an unbiased reference (ADS-B) would read as a range bias.
                             # false: eq. 3 as printed (docs/design.md §4.7)
  gate:                      # chi-square gate on co-observations (relinearized only)
    enabled: true            # refuse a co-observation whose normalised innovation at the
    probability: 0.999       # fused estimate is beyond this chi-square quantile (corrupted or
                             # mis-associated plots); counted as "gated" in radreg/status
    after_co_observations: 30   # ...once every site involved has this many co-observations
    consistency_window: 40   # a target whose last 40 innovations that passed the gate fail the
    consistency_probability: 0.999999   # chi-square test at this level is excluded from the
                             # fusion (a wrong identity); 0 = no such test
  alignment:                 # plots of a target taken at different times (docs/design.md §4.3)
    enabled: true            # each other site's plot is compared with the two plots of the
                             # target's knot site (its fastest-scanning site) around it,
                             # interpolated to its time; a unit waits for the knot plot after
                             # it (up to one scan of that site). false: pair within the tolerance
    max_gap_s: 30            # knot plots further apart are not interpolated between
    manoeuvre_accel_mps2: 1  # sd of a target's acceleration: the interpolation's error in R
                             # (0 for targets known to fly straight)
  process_noise:             # each site's bias as a random walk, sd per sqrt(s) (relinearized);
    range_m: 0               # above 0: the fused estimate is a Kalman filter with prediction
    azimuth_rad: 0           # (docs/design.md §4.4); all 0: a constant bias
    elevation_rad: 0
  change_detection:          # a sudden change of a site's bias (maintenance; docs/changes.md)
    enabled: false           # on: a likelihood-ratio test of a step of each site from any onset
    window_epochs: 60        # among the last 60 fused epochs (co-observations refused too);
    probability: 0.999999    # twice this chi-square quantile: about 0.2 false alarms per site
    reinflate_sd:            # per day. A change is located (site, onset), the estimate run again
      range_m: 500           # from its onset with the site's covariance grown by these sds, and
                             # it is published on radreg/status (recent_bias_changes)
      azimuth_rad: 0.005
      elevation_rad: 0.005
  prior:                     # beta ~ N(beta0, diag(sd^2)) for every site
    beta0: {range_m: 0, azimuth_rad: 0, elevation_rad: 0}
    sd: {range_m: 2000, azimuth_rad: 0.02, elevation_rad: 0.03}

publish:
  bias_period_s: 1           # radreg/bias at least this often (the latest estimate)
  change_fraction: 0.25      # ...and at once when a site's estimate moves by more than this
                             # fraction of its sd since the last publication (0: every epoch)
  target_bias: true          # per-target estimates on radreg/target_bias
  status_period_s: 1         # radreg/status period
  min_information_ratio: 10  # converged needs every site observable: the data inform its
                             # least informed direction 10 times more than its prior does
  converged_sd:              # ...and every site's sd at or below these
    range_m: 100
    azimuth_rad: 0.002
    elevation_rad: 0.002
