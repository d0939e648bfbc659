#pragma once
// What the mutation fuzzers (parameter_fuzzer, stl_fuzzer) share: the text and byte mutations, and
// the report of a crash, a sanitizer report or a hang, which names the input on stderr before the
// process dies, so that `--only K` reruns it.
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace bagnold::fuzz {

/// A number in [0, n) (0 for n = 0).
std::size_t pick(std::mt19937_64& rng, std::size_t n);

std::vector<std::string> lines_of(const std::string& text);
/// The lines, each ended by a newline.
std::string joined(const std::vector<std::string>& lines);

/// One byte mutation: a bit flipped, 1 to 8 bytes inserted, 1 to 60 deleted, or the text truncated.
std::string mutate_bytes(std::string bytes, std::mt19937_64& rng);

/// From now on a fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL), a sanitizer report or the hang alarm
/// prints "NAME: died on " and the current input's label.
void report_deaths_as(const char* name);

/// Labels the input about to run ("input K (--seed S --only K), what") and arms an alarm that kills
/// the process as a hang after `hang_seconds`.
void start_input(const std::string& label, double hang_seconds);

/// Disarms the alarm of start_input.
void finish_input();

}  // namespace bagnold::fuzz
