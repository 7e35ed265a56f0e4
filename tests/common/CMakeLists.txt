add_executable(test_common ConfigTest.cpp TimeTableTest.cpp TransportTest.cpp)
target_link_libraries(test_common PRIVATE fsi_common fsi_transport GTest::gtest_main)
gtest_discover_tests(test_common DISCOVERY_TIMEOUT 30)
