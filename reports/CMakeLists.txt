# The record of a run and its views: JSON, JUnit XML, (later) Markdown/HTML and plots.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT sources)
  return()
endif()
add_library(reports ${sources})
target_link_libraries(reports PUBLIC proofs nlohmann_json::nlohmann_json)
