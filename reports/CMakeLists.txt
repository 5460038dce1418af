# The record of a run and its views: JSON, JUnit XML, Markdown, HTML and gnuplot plots.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT sources)
  return()
endif()
add_library(reports ${sources})
target_link_libraries(reports PUBLIC proofs analysis nlohmann_json::nlohmann_json)
