#include "output_folder.h"

#include <fstream>

namespace bagnold::app {

std::filesystem::path prepare_output_folder(const std::filesystem::path& output) {
  const std::filesystem::path results = output / "results.h5";
  std::error_code ec;
  std::filesystem::create_directories(output, ec);
  const std::filesystem::path probe = results.string() + ".tmp";
  if (ec || !std::ofstream(probe))
    throw std::filesystem::filesystem_error("cannot write to output folder", output,
                                            ec ? ec : std::make_error_code(std::errc::permission_denied));
  std::filesystem::remove(probe);
  return results;
}

}  // namespace bagnold::app
