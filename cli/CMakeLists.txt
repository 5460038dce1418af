# The robocert command: one file per subcommand, main.cc wires them together.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(robocert ${sources})
target_link_libraries(robocert PRIVATE ${ROBOCERT_LIBRARIES} CLI11::CLI11 nlohmann_json::nlohmann_json)
