# The CUDA backend: CPU checks of its per-item math and flat scheme (always run), device
# comparisons (skipped with "no CUDA device" without fascia_cuda or a device).
fascia_add_test(test_gpu gpu/test_gpu_math.cpp gpu/test_gpu_device.cpp)
target_link_libraries(test_gpu PRIVATE fascia_gpu_host)
if(FASCIA_HAVE_CUDA)
  target_link_libraries(test_gpu PRIVATE fascia_cuda)
endif()
