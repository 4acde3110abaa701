# Tests of model; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
# TORO comes from robots/toro through tests/support (dcmstress::test_toro).
dcmstress_test(test_model_urdf_loader SOURCES test_urdf_loader.cpp LIBS dcmstress::model dcmstress::test_toro)
foreach(unit kinematics center_of_mass dynamics)
  dcmstress_test(test_model_${unit} SOURCES test_${unit}.cpp
    LIBS dcmstress::model dcmstress::test_support dcmstress::test_toro)
endforeach()
dcmstress_test(test_model_stance SOURCES test_stance.cpp LIBS dcmstress::model dcmstress::test_toro)

# The allocation test compiles the lib/model sources itself, with Eigen's
# runtime malloc guard and assertions on (test_no_allocation.cpp), and links
# tests/support's allocation counter.
get_target_property(model_sources dcmstress_model SOURCES)
get_target_property(model_dir dcmstress_model SOURCE_DIR)
list(TRANSFORM model_sources PREPEND "${model_dir}/")
dcmstress_test(test_model_no_allocation SOURCES test_no_allocation.cpp ${model_sources}
  LIBS dcmstress::common Eigen3::Eigen PkgConfig::URDFDOM dcmstress::test_support dcmstress::test_toro
       dcmstress::test_allocation_counter)
target_include_directories(test_model_no_allocation PRIVATE ${model_dir}/include)
target_compile_definitions(test_model_no_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_model_no_allocation PRIVATE -UNDEBUG)

# Every URDF under robots/ parses with urdfdom's own check_urdf (liburdfdom-tools).
find_program(CHECK_URDF check_urdf REQUIRED)
file(GLOB robot_urdfs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*/*.urdf)
foreach(urdf IN LISTS robot_urdfs)
  get_filename_component(robot_name ${urdf} NAME_WE)
  add_test(NAME check_urdf_${robot_name} COMMAND ${CHECK_URDF} ${urdf})
  set_tests_properties(check_urdf_${robot_name} PROPERTIES LABELS unit FAIL_REGULAR_EXPRESSION "[Ee]rror")
endforeach()
