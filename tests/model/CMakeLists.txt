# Tests of model; one executable per unit (dcmstress_test in cmake/dcmstress_helpers.cmake).
dcmstress_test(test_model_urdf_loader SOURCES test_urdf_loader.cpp LIBS dcmstress::model)
dcmstress_test(test_model_kinematics SOURCES test_kinematics.cpp LIBS dcmstress::model)
dcmstress_test(test_model_center_of_mass SOURCES test_center_of_mass.cpp LIBS dcmstress::model)
dcmstress_test(test_model_dynamics SOURCES test_dynamics.cpp LIBS dcmstress::model)
dcmstress_test(test_model_stance SOURCES test_stance.cpp LIBS dcmstress::model)

# The allocation test compiles the lib/model sources itself, with Eigen's
# runtime malloc guard and assertions on (test_no_allocation.cpp).
get_target_property(model_sources dcmstress_model SOURCES)
get_target_property(model_dir dcmstress_model SOURCE_DIR)
list(TRANSFORM model_sources PREPEND "${model_dir}/")
dcmstress_test(test_model_no_allocation SOURCES test_no_allocation.cpp ${model_sources}
  LIBS dcmstress::common Eigen3::Eigen PkgConfig::URDFDOM)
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
