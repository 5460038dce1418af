# Each paper's proposition as named, checkable obligations.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT sources)
  return()
endif()
find_package(TBB REQUIRED)
add_library(proofs ${sources})
target_link_libraries(proofs PUBLIC models analysis PRIVATE TBB::tbb)
