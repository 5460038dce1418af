# kdl_oracle_test compares our dynamics with KDL's (cmake/robocert_kdl.cmake).
if(TARGET kdl_oracle_test)
  robocert_link_kdl(kdl_oracle_test)
endif()
