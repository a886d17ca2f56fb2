#pragma once
// libav* reports failures as negative error codes; this turns one into an Error that says
// what was being done and libav's own words for it.
#include <string>

namespace animconv::video {

// Throws Error("<what>: <libav message>") when ret < 0; returns ret otherwise.
int checkAv(int ret, const std::string& what);

std::string avErrorText(int ret);

}  // namespace animconv::video
