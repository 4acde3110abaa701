# Tests of lib/executor: they link neither a physics engine nor the campaign layer.
foreach(unit fork_server line_journal output_folder shard task_pool)
  dcmstress_test(test_executor_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::executor dcmstress::io)
endforeach()
foreach(unit manifest progress_line signal_watcher)
  dcmstress_test(test_executor_${unit} SOURCES test_${unit}.cpp LIBS dcmstress::executor dcmstress::io LABELS unit)
endforeach()
