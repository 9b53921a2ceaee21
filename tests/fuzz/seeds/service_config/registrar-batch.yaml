version: 1
registrar:
  batch_reader_depth: 2048
  plot_reader_depth: 5000
