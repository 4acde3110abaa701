# Header-only pieces every layer may use (no dependencies of their own):
# InputError, exit statuses, the counter-based random stream.
add_library(dcmstress_common INTERFACE)
target_include_directories(dcmstress_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(dcmstress::common ALIAS dcmstress_common)
