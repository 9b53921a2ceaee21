# radreg-web: the C2 web view (radreg/bias, radreg/status, radreg/sites in; HTTP out).
# Debian builds cpp-httplib as a shared library (libcpp-httplib-dev), found with pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_page.cpp
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/page
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_page.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS page/index.html page/app.js page/style.css embed_page.cmake
  COMMENT "radreg-web: the page into web_page.cpp"
  VERBATIM)
add_library(radreg_web_program STATIC web_auth.cpp web_config.cpp web_query.cpp web_state.cpp
  web_service.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/web_page.cpp)
target_include_directories(radreg_web_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
)
target_link_libraries(radreg_web_program PUBLIC radreg_dds radreg_app nlohmann_json::nlohmann_json
  PkgConfig::HTTPLIB PRIVATE spdlog::spdlog OpenSSL::Crypto)
add_executable(radreg-web main.cpp)
target_link_libraries(radreg-web PRIVATE radreg_web_program)
