# lib/mesh: collision meshes: a URDF <mesh> filename resolved to a file
# (package:// through a package table, relative names against the URDF's
# folder), the file's vertices read with assimp (STL, OBJ, DAE), and the
# geometry both the robot folder and the engines need (scale, volume, bounding
# box, sole footprint). May use lib/common and Eigen; assimp stays private.
find_package(assimp REQUIRED)

add_library(dcmstress_mesh STATIC
  src/mesh_geometry.cpp
  src/mesh_path.cpp
  src/mesh_reader.cpp)
add_library(dcmstress::mesh ALIAS dcmstress_mesh)
target_include_directories(dcmstress_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcmstress_mesh PUBLIC dcmstress::common Eigen3::Eigen PRIVATE assimp::assimp)
