# fsi_coupler_local: the link that runs a structure and a fluid model in the coupler's own
# process (tests, studies without DDS); the only part of the coupler that needs the models.
add_library(fsi_coupler_local STATIC LocalSolverLink.cpp)
target_link_libraries(fsi_coupler_local PUBLIC fsi_coupler fsi_structure fsi_fluid)
