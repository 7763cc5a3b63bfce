# Example programs. rt_hybrid is installed (devel component) as neurocore_rt_hybrid, so an
# installed package can show its real-time numbers on the target machine.
include(GNUInstallDirs)

add_executable(rt_hybrid rt_hybrid.cpp)
target_link_libraries(rt_hybrid PRIVATE neurocore::neurocore)
set_target_properties(rt_hybrid PROPERTIES OUTPUT_NAME neurocore_rt_hybrid)
install(TARGETS rt_hybrid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT devel)

add_executable(minimal_loop minimal_loop.cpp)
target_link_libraries(minimal_loop PRIVATE neurocore::neurocore)
