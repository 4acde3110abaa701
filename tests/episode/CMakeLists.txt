# Tests of lib/episode.
dcmstress_test(test_episode_footstep_csv SOURCES test_footstep_csv.cpp LIBS dcmstress::episode)
foreach(unit walking push stumble)
  dcmstress_test(test_episode_${unit} SOURCES test_episode_${unit}.cpp LIBS dcmstress::episode dcmstress::test_toro LABELS sim)
endforeach()
