# Tests of lib/episode.
dcmstress_test(test_episode_footstep_csv SOURCES test_footstep_csv.cpp LIBS dcmstress::episode)
foreach(unit walking push stumble concurrency)
  dcmstress_test(test_episode_${unit} SOURCES test_episode_${unit}.cpp LIBS dcmstress::episode dcmstress::test_toro LABELS sim)
endforeach()
# Units that run no episode (label unit).
foreach(unit episode_result episode_toml episode_tables episode_recorder)
  dcmstress_test(test_episode_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::episode LABELS unit)
endforeach()
dcmstress_test(test_episode_episode_output SOURCES test_episode_output.cpp
  LIBS dcmstress::episode dcmstress::test_cli LABELS unit)
# TORO's assets for the footstep plan (no simulation).
dcmstress_test(test_episode_episode_timeline SOURCES test_episode_timeline.cpp
  LIBS dcmstress::episode dcmstress::test_toro LABELS unit)
