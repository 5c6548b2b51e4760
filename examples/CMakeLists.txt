add_executable(minimal minimal.cpp)
target_link_libraries(minimal PRIVATE CGAL::Nonlocal_denoising nld_flags)
target_compile_definitions(minimal PRIVATE CGAL_NLD_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

add_executable(nonlocal_denoise nonlocal_denoise.cpp)
target_link_libraries(nonlocal_denoise PRIVATE CGAL::Nonlocal_denoising nld_flags)
