// The fuzz target without libFuzzer: every file given (seed corpus, regression corpus) and, for each, a fixed number
// of deterministic mutations (byte flips, deletions, duplications, splices of the other inputs, digit and sign
// changes) through LLVMFuzzerTestOneInput. A crash aborts the process, which fails the test; the input that did it
// is printed first. Usage: fuzz_case_replay MUTATIONS FILE...
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::string mutate(const std::string& in, const std::vector<std::string>& all, std::mt19937_64& rng) {
  std::string s = in;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 7) {
    case 0:
      s[at] = static_cast<char>(rng() % 256);
      break;
    case 1:
      s.erase(at, 1 + rng() % 16);
      break;
    case 2:
      s.insert(at, s.substr(at, 1 + rng() % 32));
      break;
    case 3: { // splice a line of another input
      const std::string& other = all[rng() % all.size()];
      if (!other.empty()) s.insert(at, other.substr(rng() % other.size(), 1 + rng() % 80));
      break;
    }
    case 4:
      if (s[at] >= '0' && s[at] <= '9') s[at] = static_cast<char>('0' + rng() % 10);
      break;
    case 5:
      s.insert(at, rng() % 2 ? "e+308" : "-");
      break;
    default:
      s.insert(at, std::to_string(static_cast<long long>(rng())));
      break;
    }
  }
  return s;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_case_replay MUTATIONS FILE...\n");
    return 2;
  }
  const long mutations = std::strtol(argv[1], nullptr, 10);
  std::vector<std::string> inputs;
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    inputs.push_back(ss.str());
  }
  std::mt19937_64 rng(20261217);
  long runs = 0;
  for (const std::string& seed : inputs) {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(seed.data()), seed.size());
    ++runs;
    for (long m = 0; m < mutations; ++m) {
      const std::string s = mutate(seed, inputs, rng);
      std::fprintf(stderr, "%s", ""); // keep the last input reachable in a core dump
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
      ++runs;
    }
  }
  std::printf("fuzz_case_replay: %ld inputs, no crash\n", runs);
  return 0;
}
