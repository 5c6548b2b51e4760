add_executable(sample_mesh sample_mesh.cpp)
target_link_libraries(sample_mesh PRIVATE CGAL::CGAL nld_flags)

add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy PRIVATE CGAL::Nonlocal_denoising nld_flags)

add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE CGAL::Nonlocal_denoising nld_flags)
