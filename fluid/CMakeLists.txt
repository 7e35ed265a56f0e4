# fsi_fluid: the fluid models behind fsi-fluid (prescribed moment, lumped 0-D, finite volumes).
add_library(fsi_fluid STATIC
  FluidFactory.cpp
  LumpedFluidModel.cpp
  PrescribedFluidModel.cpp)
target_include_directories(fsi_fluid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsi_fluid PUBLIC fsi_common)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fv/CMakeLists.txt)
  add_subdirectory(fv)
  target_link_libraries(fsi_fluid PUBLIC fsi_fv)
  target_compile_definitions(fsi_fluid PRIVATE FSI_HAVE_FV=1)
endif()

add_executable(fsi-fluid main.cpp)
target_link_libraries(fsi-fluid PRIVATE fsi_fluid fsi_app)
