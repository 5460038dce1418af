# Bounds over joint space, Lyapunov functions, regions of attraction, simulation, metrics.
# Solver headers (Ipopt, CGAL, SuiteSparse) stay inside this folder's .cc files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(TBB REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto's SHA-256 for the bounds cache's digests
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT sources)
  return()
endif()
add_library(analysis ${sources})
target_link_libraries(analysis PUBLIC models
                      PRIVATE PkgConfig::IPOPT TBB::tbb CGAL::CGAL OpenSSL::Crypto yaml-cpp
                              nlohmann_json::nlohmann_json)
if(TARGET controllers)
  target_link_libraries(analysis PUBLIC controllers)
endif()
