# falsification_test runs the falsification in one- and two-thread TBB arenas.
find_package(TBB REQUIRED)
target_link_libraries(falsification_test PRIVATE TBB::tbb)
