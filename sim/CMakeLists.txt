# sim: the in-process face of the plant: one run (roadrig run), sweeps, replay of a recording,
# the closed loop in one process.
add_library(roadrig_sim STATIC run.cc sweep.cc replay.cc closed_loop.cc check.cc)
target_include_directories(roadrig_sim PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_sim PUBLIC roadrig_scenario roadrig_recording)
target_compile_definitions(roadrig_sim PRIVATE
  ROADRIG_VERSION="${PROJECT_VERSION}+${ROADRIG_GIT_VERSION}")
