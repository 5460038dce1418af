# dynamics_bench runs KDL's ChainDynParam beside our dynamics (cmake/robocert_kdl.cmake).
if(TARGET dynamics_bench)
  robocert_link_kdl(dynamics_bench)
endif()
