animconv_test(render
  SOURCES synthetic_clip.cpp render_test.cpp frame_key_test.cpp mesh_test.cpp golden_test.cpp sampler_test.cpp set_layer_test.cpp plate_bands_test.cpp png_file_test.cpp glb_damage_test.cpp ray_packets_test.cpp tile_lanes_test.cpp soft_shadow_test.cpp shadow_filter_test.cpp
  DEPS animconv::render animconv::scene TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO)
