# kdl_oracle_test compares our dynamics with KDL's (cmake/robocert_kdl.cmake).
if(TARGET kdl_oracle_test)
  robocert_link_kdl(kdl_oracle_test)
endif()
# shipped_urdf_kdl_test compares the chains of branching URDFs (tests/data/urdf) with KDL's the
# same way.
if(TARGET shipped_urdf_kdl_test)
  robocert_link_kdl(shipped_urdf_kdl_test)
endif()
