# The Embree renderer (docs/render.md): animation.glb + the scene's stage -> frames/NNNNN.png.
animconv_library(render
  SOURCES mesh.cpp animation_clip.cpp gltf_accessor.cpp set_builder.cpp render_scene.cpp camera.cpp
          lights.cpp cmj_table.cpp light_sampling.cpp ray_packets.cpp hit_batch.cpp tile_lanes.cpp shadow_filter.cpp set_tracer.cpp set_layer.cpp integrator.cpp shading.cpp image_io.cpp frame_key.cpp plate_files.cpp clip_frames.cpp render_animation.cpp plate_pass.cpp
  DEPS animconv::core animconv::scene animconv::figure animconv::direction embree TBB::tbb
       OpenEXR::OpenEXR TinyGLTF::TinyGLTF glm::glm fmt::fmt)

# The hits' lighting loops vectorize: a square root is one instruction only without errno, and
# no multiply-add may fuse, so every SIMD clone rounds as the one-by-one path does.
set_source_files_properties(tile_lanes.cpp shadow_filter.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")

# The raw-Embree limit and the renderer's own rays per second on one frame (scripts/bench.d/60-render).
add_executable(animconv-render-bench render_bench.cpp)
target_link_libraries(animconv-render-bench PRIVATE animconv::render CLI11::CLI11)
animconv_warnings(animconv-render-bench)
set_target_properties(animconv-render-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The grain of a few frames at a few sample counts against a reference, and their cost
# (scripts/bench.d/65-quality).
add_executable(animconv-quality-bench quality_bench.cpp scene_export.cpp)
target_link_libraries(animconv-quality-bench PRIVATE animconv::render CLI11::CLI11 OpenImageIO::OpenImageIO fmt::fmt
                      nlohmann_json::nlohmann_json)
animconv_warnings(animconv-quality-bench)
set_target_properties(animconv-quality-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
