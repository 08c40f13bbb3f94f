// Resource limits on map input (src/io/limits.hpp, docs/design.md §2.5): a file's
// size and the sizes it declares are refused with a MapError naming the file and
// the numbers before anything is allocated for them (under ASan an allocation of
// the declared size would abort the test), and a semantic map of 10^6 features
// loads (no time is asserted; the measurement is in docs/design.md §2.5).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include "io/limits.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "map/map_impl.hpp"
#include "temp_dir.hpp"
#include "test_text.hpp"

namespace laneplan::io {
namespace {

using test::same_file;

namespace fs = std::filesystem;
using test::TempDir;

const std::string kSemantic = R"({"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"kind": "passage", "id": "P"},
   "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,4],[0,4],[0,0]]]}},
  {"type": "Feature", "properties": {"kind": "lane", "id": "L"},
   "geometry": {"type": "LineString", "coordinates": [[1,2],[9,2]]}}]})";

// The MapError of f: tied to file (and feature index), its message holding every
// fragment.
template <typename F>
void expect_refused(F&& f, const std::string& file, long index,
                    std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "accepted, expected an error on " << file;
  } catch (const MapError& e) {
    EXPECT_TRUE(same_file(e.file(), file)) << e.what();
    EXPECT_EQ(e.feature_index(), index) << e.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(e.message().find(fragment), std::string::npos) << fragment << " in " << e.what();
    }
  }
}

// A file of `bytes` zero bytes that takes no disk space.
std::string sparse_file(const TempDir& dir, const std::string& name, std::uintmax_t bytes) {
  const std::string path = dir.write(name, "");
  fs::resize_file(path, bytes);
  return path;
}

TEST(IoLimits, LimitsAreOneCoherentSet) {
  EXPECT_EQ(limits::kMaxAllocationBytes, std::uint64_t{4} << 30);
  EXPECT_EQ(limits::kMaxRasterCells * limits::kBytesPerCell, limits::kMaxAllocationBytes);
  EXPECT_EQ(limits::kMaxRasterCells, std::uint64_t{1} << 28);
  EXPECT_LE(limits::kMaxFileBytes, limits::kMaxAllocationBytes);
  EXPECT_LT(limits::kMaxDocumentBytes, limits::kMaxFileBytes);
  EXPECT_LT(limits::kMaxYamlBytes, limits::kMaxDocumentBytes);
  EXPECT_EQ(limits::power_text(std::uint64_t{1} << 28), "268435456 (2^28)");
  EXPECT_EQ(limits::power_text(1000), "1000");
  EXPECT_EQ(limits::bytes_text(limits::kMaxAllocationBytes), "4 GiB");
  EXPECT_EQ(limits::bytes_text(limits::kMaxDocumentBytes), "256 MiB");
  EXPECT_EQ(limits::bytes_text(limits::kMaxYamlBytes), "1 MiB");
  EXPECT_EQ(limits::bytes_text(1000), "1000 bytes");
}

TEST(IoLimits, PgmHeaderOf100000By100000IsRefusedBeforeAllocating) {
  // 10^10 cells (10 GB of pixels): the header alone is refused.
  expect_refused([] { parse_pgm("P5 100000 100000 255\n", "huge.pgm"); }, "huge.pgm", -1,
                 {"image size 100000 x 100000", "10000000000 cells",
                  "above the limit of 268435456 (2^28) cells", "4 GiB at 16 bytes a cell"});
  expect_refused([] { parse_pgm("P2 100000 100000 255\n0 0 0\n", "huge.pgm"); }, "huge.pgm", -1,
                 {"image size 100000 x 100000", "10000000000 cells"});
  // One cell over the limit, one row of 2^28 + 1.
  expect_refused([] { parse_pgm("P5 268435457 1 255\n", "long.pgm"); }, "long.pgm", -1,
                 {"268435457 cells", "268435456 (2^28)"});
}

TEST(IoLimits, MapServerYamlWithTooLargeImageIsRefusedNamingTheImage) {
  const TempDir dir;
  dir.write("occ/huge.pgm", "P5\n# 100000 x 100000 at 5 cm: a 5 km square\n100000 100000\n255\n");
  const std::string yaml =
      dir.write("occ/huge.yaml", "image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  expect_refused([&] { load_occupancy(yaml); }, dir.path("occ/huge.pgm"), -1,
                 {"image size 100000 x 100000", "10000000000 cells", "268435456 (2^28)"});
  // The same through a manifest: load_map names the image too.
  dir.write("occ/map.geojson", kSemantic);
  const std::string manifest =
      dir.write("occ/map.yaml", "laneplan_map: 1\nsemantic: map.geojson\noccupancy: huge.yaml\n");
  expect_refused([&] { load_map(manifest); }, dir.path("occ/huge.pgm"), -1,
                 {"image size 100000 x 100000"});
}

TEST(IoLimits, ImageBuiltInCodeAboveTheCellLimitIsRefused) {
  PgmImage image;
  image.width = 1 << 15;
  image.height = 1 << 14;  // 2^29 cells, but no pixels: refused before anything else
  OccupancyYaml yaml;
  yaml.image = "code.pgm";
  yaml.resolution = 0.05;
  expect_refused([&] { occupancy_from_image(image, yaml, "code.yaml"); }, "code.yaml", -1,
                 {"image code.pgm of 32768 x 16384 = 536870912 cells", "268435456 (2^28)"});
}

TEST(IoLimits, ManifestWhoseResolutionImpliesAHugeStaticLayerIsRefused) {
  const TempDir dir;
  // A 2 km passage at grid_resolution 5 mm: 400090 x 400090 = 1.6e11 cells (160 GB).
  dir.write("m/big.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "passage", "id": "P"},
     "geometry": {"type": "Polygon",
                  "coordinates": [[[0,0],[2000,0],[2000,2000],[0,2000],[0,0]]]}}]})");
  const std::string manifest =
      dir.write("m/map.yaml",
                "laneplan_map: 1\nsemantic: big.geojson\nparameters:\n  grid_resolution: 0.005\n");
  // Beyond the 32-bit cell indices of the grid searches, whatever its memory.
  expect_refused([&] { load_map(manifest); }, manifest, -1,
                 {"span 2000 m x 2000 m", "grid_resolution 0.005 m", "400144 x 400144",
                  "more than 2147483647 (2^31 - 1", "raise grid_resolution"});
  // validate lists it as one error of the manifest.
  MapData data;
  const Diagnostics diagnostics = read_map(manifest, data);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_NE(diagnostics[0].format().find("map.yaml:-:error: the map's areas and lanes span"),
            std::string::npos)
      << diagnostics[0].format();
  // At 9 cm: 22234^2 = 4.9e8 cells, all near the passage: 121 104 tiles of 32 KiB
  // (3.7 GiB) fit; at 8 cm 152 881 tiles (4.7 GiB) do not.
  const std::string fits =
      dir.write("m/fits.yaml",
                "laneplan_map: 1\nsemantic: big.geojson\nparameters:\n  grid_resolution: 0.09\n");
  MapData fitting;
  EXPECT_TRUE(read_map(fits, fitting).empty());
  const std::string over =
      dir.write("m/over.yaml",
                "laneplan_map: 1\nsemantic: big.geojson\nparameters:\n  grid_resolution: 0.08\n");
  expect_refused([&] { load_map(over); }, over, -1,
                 {"25013 x 25013", "152881 tiles of 64 x 64 cells near passable areas",
                  "above the limit of 4 GiB", "raise grid_resolution"});
  // At 20 cm the same map is about 10^8 cells: it loads.
  const std::string coarse =
      dir.write("m/coarse.yaml",
                "laneplan_map: 1\nsemantic: big.geojson\nparameters:\n  grid_resolution: 0.2\n");
  EXPECT_EQ(load_map(coarse).areas.size(), 1u);
}

// A huge box is no longer refused: two 10 m passages 20 km apart at 5 cm span
// 400 218 x 218 cells (87 MB dense), but only the tiles near them hold cells.
TEST(IoLimits, HugeBoxWithSmallPassableAreaBuildsInSmallMemory) {
  const TempDir dir;
  dir.write("m/far.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "passage", "id": "A"},
     "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,10],[0,10],[0,0]]]}},
    {"type": "Feature", "properties": {"kind": "passage", "id": "B"},
     "geometry": {"type": "Polygon",
                  "coordinates": [[[20000,0],[20010,0],[20010,10],[20000,10],[20000,0]]]}},
    {"type": "Feature", "properties": {"kind": "lane", "id": "L"},
     "geometry": {"type": "LineString", "coordinates": [[1,5],[9,5]]}}]})");
  const std::string manifest =
      dir.write("m/map.yaml",
                "laneplan_map: 1\nsemantic: far.geojson\nparameters:\n  grid_resolution: 0.05\n");
  const auto map = Map::build(load_map(manifest));
  EXPECT_GT(static_cast<double>(map->stats().grid_width) * map->stats().grid_height, 8e7);
  EXPECT_LT(detail::impl_of(*map).static_layer.bytes(), std::size_t{1} << 20);
  EXPECT_EQ(map->static_cell({20005, 5}), StaticCell::kFree);
}

TEST(IoLimits, IntersectionWhosePotentialMapIsTooLargeIsRefusedNamingIt) {
  const TempDir dir;
  // With an occupancy map the static layer is the image's, but each intersection
  // still gets a potential map at grid_resolution: 3 km at 5 cm is 60041^2 cells.
  dir.write("m/occ.pgm", "P5 2 2 255\n\xfe\xfe\xfe\xfe");
  dir.write("m/occ.yaml", "image: occ.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  dir.write("m/x.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"kind": "lane", "id": "L"},
     "geometry": {"type": "LineString", "coordinates": [[1,2],[9,2]]}},
    {"type": "Feature", "properties": {"kind": "intersection", "id": "X"},
     "geometry": {"type": "Polygon",
                  "coordinates": [[[0,0],[3000,0],[3000,3000],[0,3000],[0,0]]]}}]})");
  const std::string manifest =
      dir.write("m/map.yaml", "laneplan_map: 1\nsemantic: x.geojson\noccupancy: occ.yaml\n");
  expect_refused([&] { load_map(manifest); }, dir.path("m/x.geojson"), 1,
                 {"intersection of 3000 m x 3000 m", "grid_resolution 0.05 m", "60041 x 60041",
                  "268435456 (2^28)"});
  try {
    load_map(manifest);
  } catch (const MapError& e) {
    EXPECT_EQ(e.feature_id(), "X");
  }
}

TEST(IoLimits, FilesAboveTheirSizeLimitAreRefusedByTheirSizeOnDisk) {
  const TempDir dir;
  // Sparse files: their size is on disk, not their bytes, and none is read.
  const std::string semantic = sparse_file(dir, "m/big.geojson", limits::kMaxDocumentBytes + 1);
  const std::string manifest = dir.write("m/map.yaml", "laneplan_map: 1\nsemantic: big.geojson\n");
  expect_refused([&] { load_map(manifest); }, semantic, -1,
                 {"semantic GeoJSON file of 268435457 bytes on disk",
                  "above the limit of 256 MiB (268435456 bytes)"});

  const std::string big_manifest = sparse_file(dir, "m/big.yaml", limits::kMaxYamlBytes + 1);
  expect_refused([&] { load_map(big_manifest); }, big_manifest, -1,
                 {"manifest of 1048577 bytes on disk", "above the limit of 1 MiB"});

  dir.write("m/tiny.geojson", kSemantic);
  const std::string occ_yaml = sparse_file(dir, "m/occ.yaml", limits::kMaxYamlBytes + 1);
  const std::string with_occ =
      dir.write("m/occ_map.yaml", "laneplan_map: 1\nsemantic: tiny.geojson\noccupancy: occ.yaml\n");
  expect_refused([&] { load_map(with_occ); }, occ_yaml, -1,
                 {"map_server YAML of 1048577 bytes on disk", "1 MiB"});

  // An image one byte above the 4 GiB ceiling.
  const std::string image = sparse_file(dir, "m/img.pgm", limits::kMaxFileBytes + 1);
  const std::string img_yaml =
      dir.write("m/img.yaml", "image: img.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  expect_refused([&] { load_occupancy(img_yaml); }, image, -1,
                 {"occupancy image of 4294967297 bytes on disk", "above the limit of 4 GiB"});
}

TEST(IoLimits, ReadFileCountsBytesOfAFileWithoutASize) {
  const TempDir dir;
  const std::string path = dir.write("small.txt", std::string(100, 'x'));
  EXPECT_EQ(read_file(path, 100).size(), 100u);
  expect_refused([&] { read_file(path, 99, "test file"); }, path, -1,
                 {"test file of 100 bytes on disk", "above the limit of 99 bytes"});
#ifdef __linux__
  // /proc files report size 0: their bytes are counted as they are read.
  expect_refused([] { read_file("/proc/self/maps", 10, "test file"); }, "/proc/self/maps", -1,
                 {"or more", "above the limit of 10 bytes"});
#endif
}

// The text of a sparse file, mapped: the importers' document limit is tested on
// 256 MiB + 1 bytes that take no memory, since the limit is checked before any
// byte is touched.
class MappedFile {
 public:
  MappedFile(const std::string& path, std::size_t size) : size_(size) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd >= 0) {
      void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
      if (p != MAP_FAILED) data_ = static_cast<const char*>(p);
      ::close(fd);
    }
  }
  ~MappedFile() {
    if (data_ != nullptr) ::munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  bool ok() const { return data_ != nullptr; }
  std::string_view text() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_;
};

TEST(IoLimits, ImportedDocumentsAboveTheLimitAreRefusedBeforeParsing) {
  const TempDir dir;
  const std::size_t size = limits::kMaxDocumentBytes + 1;
  const MappedFile mapped(sparse_file(dir, "big.geojson", size), size);
  ASSERT_TRUE(mapped.ok());
  const auto expect_one_error = [](const Diagnostics& diagnostics, const std::string& fragment) {
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].file, "big.in");
    EXPECT_NE(diagnostics[0].message.find(fragment), std::string::npos) << diagnostics[0].format();
    EXPECT_NE(diagnostics[0].message.find("above the limit of 256 MiB (268435456 bytes)"),
              std::string::npos)
        << diagnostics[0].format();
  };
  MapData data;
  expect_one_error(import::import_nav2_text(mapped.text(), "big.in", {}, data),
                   "route graph of 268435457 bytes");
  import::Lanelet2Options options;
  options.origin_lat = 49.0;
  options.origin_lon = 8.4;
  expect_one_error(import::import_lanelet2_text(mapped.text(), "big.in", options, data),
                   "OSM XML file of 268435457 bytes");
}

// 10^6 features: 250 000 passages and 750 000 lanes, with ids, about 100 MB of
// GeoJSON. "Loads" is io::load_map (the files and their checks); Map::build of
// 10^6 lanes is a benchmark, not a unit test. No time is asserted here: the
// measurement is in docs/design.md §2.5.
TEST(IoLimits, SemanticMapOfAMillionFeaturesLoads) {
  constexpr int kFeatures = 1'000'000;
  constexpr int kSide = 1000;
  std::string text = R"({"type":"FeatureCollection","features":[)";
  text.reserve(std::size_t{110} * kFeatures);
  for (int i = 0; i < kFeatures; ++i) {
    const std::string x = std::to_string((i % kSide) * 10);
    const std::string x8 = std::to_string((i % kSide) * 10 + 8);
    const std::string y = std::to_string((i / kSide) * 10);
    const std::string y8 = std::to_string((i / kSide) * 10 + 8);
    if (i > 0) text += ",\n";
    if (i % 4 == 0) {
      text += R"({"type":"Feature","properties":{"kind":"passage","id":"P)" + std::to_string(i) +
              R"("},"geometry":{"type":"Polygon","coordinates":[[[)" + x + "," + y + "],[" + x8 +
              "," + y + "],[" + x8 + "," + y8 + "],[" + x + "," + y8 + "],[" + x + "," + y +
              "]]]}}";
    } else {
      text += R"({"type":"Feature","properties":{"kind":"lane","id":"L)" + std::to_string(i) +
              R"("},"geometry":{"type":"LineString","coordinates":[[)" + x + "," + y + ".5],[" +
              x8 + "," + y + ".5]]}}";
    }
  }
  text += "]}\n";
  ASSERT_LT(text.size(), limits::kMaxDocumentBytes);
  const TempDir dir("million");
  dir.write("million.geojson", text);
  text = std::string();
  // At 1 m the static layer of the 10 km square is 10^8 cells: within the limit.
  const std::string manifest =
      dir.write("million.yaml",
                "laneplan_map: 1\nsemantic: million.geojson\nparameters:\n  grid_resolution: 1\n");
  const MapData data = load_map(manifest);
  EXPECT_EQ(data.areas.size(), 250'000u);
  EXPECT_EQ(data.lanes.size(), 750'000u);
  EXPECT_EQ(data.lanes.back().id, "L999999");
  EXPECT_EQ(data.lanes.back().feature_index, 999'999);
  EXPECT_EQ(data.areas.back().id, "P999996");
}

}  // namespace
}  // namespace laneplan::io
