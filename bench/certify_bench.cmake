# certify_bench runs its baselines in a one-thread TBB arena.
find_package(TBB REQUIRED)
target_link_libraries(certify_bench PRIVATE TBB::tbb)
