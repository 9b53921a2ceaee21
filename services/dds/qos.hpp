#pragma once
// The QoS of every radreg topic (docs/design.md §1), set explicitly on both sides. A Fast DDS XML
// profiles file may override any of them: a profile named "<topic>.writer" or "<topic>.reader"
// (e.g. "radreg/plots.writer") replaces the code default for that entity.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

namespace radreg::dds {

namespace fdds = eprosima::fastdds::dds;

// Plots: reliable, transient-local, keep-last `history_depth`, one instance. The history is
// what a site can hand to a registrar that starts (or reconnects) late: depth >= plot rate x
// the longest registrar absence to bridge.
fdds::DataWriterQos plots_writer_qos(int history_depth);
// Keep-all, so that a slow reader pushes back on the writer instead of dropping.
fdds::DataReaderQos plots_reader_qos(int max_samples);
// A display's view of plots (radreg-web's map): best effort, volatile, keep-last `depth`, so
// that it never holds a site's writer back; at high rates it sees a sample of the plots.
fdds::DataReaderQos plots_display_reader_qos(int depth);
// Plot batches: the same as plots, counted in batches (a site keeps
// ceil(history_depth / max_plots) of them).
fdds::DataWriterQos plot_batches_writer_qos(int history_batches);
fdds::DataReaderQos plot_batches_reader_qos(int max_batches);
// Sites: reliable, transient-local, keep-last 1 per site.
fdds::DataWriterQos sites_writer_qos();
fdds::DataReaderQos sites_reader_qos();
// Bias: reliable, transient-local, keep-last 1: a display that joins late gets the latest.
fdds::DataWriterQos bias_writer_qos();
fdds::DataReaderQos bias_reader_qos(int depth);
// Per-target diagnostics: best effort, volatile, keep-last 1 per target.
fdds::DataWriterQos target_bias_writer_qos();
fdds::DataReaderQos target_bias_reader_qos();
// Status: reliable, transient-local, keep-last 1 per registrar.
fdds::DataWriterQos status_writer_qos();
fdds::DataReaderQos status_reader_qos();
// Shards: reliable, transient-local, keep-all up to `depth` per shard instance (a part is never
// replaced before it is read: the fusion needs every epoch's); fused states likewise, one
// instance. A restarted fusion node or shard finds the last `depth` of them.
fdds::DataWriterQos information_writer_qos(int depth);
fdds::DataReaderQos information_reader_qos(int depth);
fdds::DataWriterQos fused_state_writer_qos(int depth);
fdds::DataReaderQos fused_state_reader_qos(int depth);

}  // namespace radreg::dds
