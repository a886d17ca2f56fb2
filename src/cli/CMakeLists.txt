# Links every stage library that exists.
add_executable(animconv
  main.cpp options.cpp run_pipeline.cpp pipeline.cpp preflight.cpp run_report.cpp child_stage.cpp
  cmd_plan.cpp cmd_say.cpp cmd_speak.cpp cmd_behave.cpp cmd_animate.cpp cmd_direct.cpp cmd_render.cpp cmd_mux.cpp cmd_export.cpp)
target_compile_definitions(animconv PRIVATE ANIMCONV_VERSION="${PROJECT_VERSION}")
set(_stage_targets)
foreach(stage IN LISTS ANIMCONV_STAGES)
  if(TARGET animconv_${stage})
    list(APPEND _stage_targets animconv::${stage})
  endif()
endforeach()
if(TARGET animconv_farm)
  list(APPEND _stage_targets animconv::farm)
  target_compile_definitions(animconv PRIVATE ANIMCONV_FARM=1)
endif()
target_link_libraries(animconv PRIVATE ${_stage_targets} CLI11::CLI11 fmt::fmt)
animconv_warnings(animconv)
set_target_properties(animconv PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
