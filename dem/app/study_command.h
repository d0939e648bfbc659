// `bagnold study NAME [--quick|--full|--smoke] [--output DIR]`: runs one of the studies in studies/<folder>/.
#pragma once

#include <string>
#include <vector>

namespace bagnold::app {

/// One registered study: the name on the command line, its folder under studies/, and what it shows.
struct Study {
  std::string name, folder, summary;
};

/// Every study `bagnold study` can run, in the order `--help` lists them.
const std::vector<Study>& registered_studies();

/// Runs the study's driver, studies/<folder>/run.sh MODE OUTPUT (MODE quick, full or smoke: the
/// seconds-long version of a study whose quick one takes minutes, else its quick one), in place of this
/// process, with BAGNOLD set to this executable. Throws cli::UsageError on a bad command line or an
/// unknown name (listing the known ones).
int run_study_command(const std::vector<std::string>& args);

}  // namespace bagnold::app
