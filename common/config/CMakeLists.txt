# Reading configuration: YAML with errors that name file, line, key path and value, and the
# readers of what scenarios and service configs share (site descriptor, bias, engine section).
add_library(radreg_config STATIC
  src/engine_reader.cpp
  src/engine_settings_text.cpp
  src/yaml_field.cpp
)
target_include_directories(radreg_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(radreg_config PUBLIC radreg_core yaml-cpp)
