version: 1
site:
  id: A
  source: scenario
  scenario: x.yaml
  batch: {max_plots: 256, max_delay_ms: 20}
