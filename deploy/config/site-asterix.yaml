# radreg-site beside a real radar: its ASTERIX CAT048 target reports (and CAT034 north
# markers) over UDP, published as plots. Schema version 1; units SI and radians.
version: 1

dds:
  domain: 0                  # DDS domain id, 0..232 (--domain overrides)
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
  id: A                      # (example) the site's id on radreg/sites and radreg/plots
  source: asterix            # the radar's own reports
  asterix:
    udp: "239.255.48.1:8600" # (example) ADDRESS:PORT to listen on; a multicast group (224/4)
                             # is joined on `interface`. Or, instead of udp:
    # file: recording.ast    # a recording (concatenated data blocks, as radreg-sim
                             # --asterix-out writes), paced by `speed` as a CSV replay. Or:
    # pcap: lines.pcapng     # a packet capture (pcap or pcapng: Ethernet, VLAN, Linux
                             # cooked, raw IPv4), each UDP datagram as it was received
    # destination: "239.255.48.1:8600"  # pcap only: use the datagrams to this ADDRESS:PORT,
                             # ADDRESS or :PORT; default: every UDP datagram (both lines)
    interface: 127.0.0.1     # (example) the interface's IPv4 address for the multicast group;
                             # default: any
    sac: 0                   # (example) the radar's System Area Code and System Identification
    sic: 1                   # Code (I048/010); reports of any other source are counted, ignored
    # date: 2026-12-16       # UTC date of the first report (I048/140 is a time of day; the
                             # midnight roll-over is followed). Default: today's UTC date
    earth_model: four_thirds # how the radar turns its elevation into I048/110's height:
                             # four_thirds (R = 4/3 x 6 371 km) or spherical (6 371 km); the
                             # height is taken on the datum of the site's height_m
    duplicate_window_s: 2    # a report equal to one this long before (source, time of day,
                             # position, height, address) is a redundant line's copy:
                             # counted as duplicate, used once. 0: every report used
    # cat021_edition: "2"    # an ADS-B station (descriptor kind: adsb) reads CAT021: "2"
                             # (2.1-2.7, the default), "0.23" or "0.26" (0.24-0.26)
  descriptor:                # (example) where the radar stands and how noisy it is (or
    lat_deg: 68.92           # `scenario:` naming a scenario with a site of this id); the
    lon_deg: -137.25         # sds published add CAT048's quantisation (docs/asterix.md)
    height_m: 50.93
    sigma_range_m: 400
    sigma_azimuth_deg: 0.1
    sigma_elevation_deg: 0.1
    scan_period_s: 4
  history_depth: 100000      # plots kept for a registrar that joins or reconnects late
  # batch:                   # plots per DDS sample (docs/service.md); max_plots 1 (the
  #   max_plots: 256         # default): each plot a Plot on radreg/plots; more: batches on
  #   max_delay_ms: 20       # radreg/plot_batches, leaving full or this long after their first
                             # plot. --batch N overrides max_plots
  linger_s: 30               # at a stop: wait this long for delivery
