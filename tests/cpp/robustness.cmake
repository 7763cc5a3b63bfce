# Randomized closed-loop robustness test, its own program (it owns the counting allocators,
# like the GoogleTest binary does). The default case count, with a fixed seed, runs for about
# 30-60 s in Release (`make soak` runs a million cases with a random seed);
# `ctest -LE robustness` skips it, `neurocore_robustness --cases N` sizes it by hand.
add_executable(neurocore_robustness "${CMAKE_CURRENT_LIST_DIR}/robustness_main.cpp")
target_link_libraries(neurocore_robustness PRIVATE neurocore::neurocore)
# examples/decoupled_joints.hpp: the n-joint plant of the Dynamic cases
target_include_directories(neurocore_robustness PRIVATE ${PROJECT_SOURCE_DIR}/examples)
# With Pinocchio, a share of the Dynamic cases steps a RobotArm built from a random URDF chain,
# and the baselines run on its nominal model.
if(NEUROCORE_HAVE_PINOCCHIO)
  target_link_libraries(neurocore_robustness PRIVATE neurocore::robot)
  target_compile_definitions(neurocore_robustness PRIVATE NEUROCORE_ROBUSTNESS_ROBOTS)
endif()
# With MuJoCo, a share steps a MujocoArm built from a random URDF chain.
if(NEUROCORE_HAVE_MUJOCO)
  target_link_libraries(neurocore_robustness PRIVATE neurocore::mujoco)
  target_compile_definitions(neurocore_robustness PRIVATE NEUROCORE_ROBUSTNESS_MUJOCO)
endif()
# Under the sanitizers every tick is several times slower: a tenth of the cases keeps the run short.
if(NEUROCORE_SANITIZE)
  add_test(NAME neurocore_robustness COMMAND neurocore_robustness --cases 1500)
else()
  add_test(NAME neurocore_robustness COMMAND neurocore_robustness)
endif()
set_tests_properties(neurocore_robustness PROPERTIES TIMEOUT 600 LABELS robustness)
