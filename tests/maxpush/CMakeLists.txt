# Tests of lib/maxpush.
foreach(unit max_push_search max_push_toml max_push_spec curve_search curve_toml)
  dcmstress_test(test_maxpush_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::maxpush)
endforeach()
# Units that write files in tests/support's scratch folder (dcmstress::test_cli).
foreach(unit max_push_journal max_push_progress)
  dcmstress_test(test_maxpush_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::maxpush dcmstress::test_cli LABELS unit)
endforeach()
# TORO's assets, though every trial is journalled and no episode runs.
dcmstress_test(test_maxpush_max_push_runner SOURCES test_max_push_runner.cpp
  LIBS dcmstress::maxpush dcmstress::test_cli dcmstress::test_toro LABELS unit)
dcmstress_test(test_maxpush_curve_journal SOURCES test_curve_journal.cpp
  LIBS dcmstress::maxpush dcmstress::test_cli dcmstress::test_toro LABELS unit)
dcmstress_test(test_maxpush_curve_nuisance SOURCES test_curve_nuisance.cpp
  LIBS dcmstress::maxpush dcmstress::test_toro LABELS unit)
dcmstress_cli_test(test_maxpush_cli SOURCES test_cli_max_push.cpp)
dcmstress_cli_test(test_maxpush_cli_curve SOURCES test_cli_curve.cpp)
