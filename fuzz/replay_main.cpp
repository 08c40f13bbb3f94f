// A main() for the fuzz targets in builds without libFuzzer (gcc, CTest): feeds
// every file named on the command line, or found under a named directory, to
// LLVMFuzzerTestOneInput once, like fmt's FMT_FUZZ_LINKMAIN.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

bool run_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path.string() << ": cannot read\n";
    return false;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  // A copy the size of the input, so that reads past the end are caught by ASan.
  std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  LLVMFuzzerTestOneInput(data.data(), data.size());
  return true;
}

// Files of a directory in name order, so that runs are reproducible.
std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " FILE_OR_DIR...\n";
    return 2;
  }
  std::size_t runs = 0;
  bool ok = true;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg = argv[i];
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      for (const fs::path& file : files_under(arg)) runs += run_file(file) ? 1 : 0;
    } else if (fs::exists(arg, ec)) {
      runs += run_file(arg) ? 1 : 0;
    } else {
      std::cerr << arg.string() << ": no such file or directory\n";
      ok = false;
    }
  }
  std::cout << "ran " << runs << " inputs\n";
  return ok ? 0 : 1;
}
