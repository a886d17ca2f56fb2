#pragma once
// scenes/bank.json as the behave tests vary it.
#include <functional>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace animconv::test {

// scenes/bank.json, with `edit` applied to its JSON before it is loaded.
scene::Scene bankScene(const std::function<void(nlohmann::json&)>& edit = {});

}  // namespace animconv::test
