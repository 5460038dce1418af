# The JUnit test parses the XML with tinyxml2 (installed with urdfdom).
find_package(tinyxml2 REQUIRED)
target_link_libraries(junit_test PRIVATE tinyxml2::tinyxml2)
