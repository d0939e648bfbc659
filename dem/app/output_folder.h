#pragma once
// A run's output folder, checked before the run: created if missing and probed for writing, so an
// unwritable folder fails at once (std::filesystem::filesystem_error), not after hours of work.
#include <filesystem>

namespace bagnold::app {

// Returns output / "results.h5".
std::filesystem::path prepare_output_folder(const std::filesystem::path& output);

}  // namespace bagnold::app
