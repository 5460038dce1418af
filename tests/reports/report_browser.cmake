# The browser test decodes Chromium's PNG screenshot with zlib.
find_package(ZLIB REQUIRED)
target_link_libraries(report_browser_test PRIVATE ZLIB::ZLIB)
