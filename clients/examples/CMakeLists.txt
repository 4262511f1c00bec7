# Stand-alone examples for integrators (docs/integration.md): they use the
# vendor's API and the generated types directly, not mpcg's C++ layer.
add_executable(nav_feeder nav_feeder.c)
target_link_libraries(nav_feeder PRIVATE mpcg_idl_cyclone CycloneDDS::ddsc)
