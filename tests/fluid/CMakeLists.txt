add_executable(test_fluid LumpedFluidModelTest.cpp)
target_link_libraries(test_fluid PRIVATE fsi_fluid GTest::gtest_main)
gtest_discover_tests(test_fluid DISCOVERY_TIMEOUT 30)
add_subdirectory(fv)
