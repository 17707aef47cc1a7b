# Benchmarks (Google Benchmark). Each prints the figure its issue asks for.
foreach(dir geometry analytic fem mesh leg batch joints sensitivity startup)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
