# ASTERIX: CAT048 target reports, CAT021 ADS-B reports and CAT034 service messages, decoded and
# written, and the
# mapping between a radar's reports and radreg plots, redundant lines' copies, and UDP
# datagrams from packet captures (libpcap). Depends on core's types only.
add_library(radreg_asterix STATIC
  src/data_block.cpp
  src/cat048.cpp
  src/cat021.cpp
  src/cat034.cpp
  src/radar_plots.cpp
  src/duplicates.cpp
  src/site_feed.cpp
  src/network_feed.cpp
  src/capture.cpp
)

target_include_directories(radreg_asterix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(radreg_asterix PUBLIC radreg_core PRIVATE PkgConfig::PCAP)
