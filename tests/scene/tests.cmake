fascia_add_test(test_scene scene/test_scene_loader.cpp scene/test_scene_limits.cpp scene/test_scene_loads.cpp)
