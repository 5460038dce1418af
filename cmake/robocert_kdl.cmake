# KDL as an independent oracle (tests) and baseline (bench): Debian's orocos-kdl and kdl_parser.
# kdl_parser's CMake config pulls in ROS 2's ament and pluginlib and fails outside a ROS
# workspace, so its library and header are found directly. KDL was built for SSE2: code that
# includes its headers gets Eigen's matching alignment flags, or Eigen objects crossing into the
# library crash on misaligned allocation.
function(robocert_link_kdl target)
  find_package(orocos_kdl REQUIRED)
  find_library(ROBOCERT_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
  find_path(ROBOCERT_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
  target_include_directories(${target} PRIVATE ${orocos_kdl_INCLUDE_DIRS}
                             ${ROBOCERT_KDL_PARSER_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${ROBOCERT_KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES}
                        urdfdom::urdfdom_model)
  target_compile_definitions(${target} PRIVATE EIGEN_MAX_ALIGN_BYTES=16
                             EIGEN_MALLOC_ALREADY_ALIGNED=1)
endfunction()
