# Seed: a site config with an ASTERIX source and DDS-Security.
version: 1
dds:
  security: {identity_ca: ca.pem, certificate: a.pem, private_key: a.key, permissions_ca: p.pem,
             governance: g.p7s, permissions: a.p7s}
site:
  id: A
  source: asterix
  asterix: {udp: "239.1.2.3:8600", interface: 127.0.0.1, sac: 1, sic: 2, date: 2026-12-16,
            earth_model: four_thirds}
  descriptor: {lat_deg: 68.92, lon_deg: -137.25, height_m: 50.93, sigma_range_m: 400,
               sigma_azimuth_deg: 0.1, sigma_elevation_deg: 0.1, scan_period_s: 4}
  speed: max
