# The files of models/ damaged one class of bad input at a time, through the programs that read
# them: animconv check and the stage, animconv-make-models for figures.json.
animconv_test(models SOURCES damaged_models_test.cpp DEPS animconv::core nlohmann_json::nlohmann_json)
add_dependencies(test_models animconv-make-models)
