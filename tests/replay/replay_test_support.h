#pragma once
// Helpers of the replay tests: the recorded real-kernel game, a scratch folder, and re-packing a 7z log
// with one record changed or left out (libarchive writes 7z too).
#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rcrs::replay::test {

/// The recorded game: rcrs-server on the test map with 3 fires, our team, 60 steps (data/README.md).
inline std::filesystem::path fixture_dir() { return std::filesystem::path(RCRS_REPLAY_DATA) / "test-map-fires"; }
inline std::filesystem::path fixture_log() { return fixture_dir() / "rescue.log.7z"; }

/// A fresh scratch folder for one test, of this process (parallel tests and runs never share one); removed
/// when the test program ends (set RCRS_KEEP_SCRATCH to keep them).
inline std::filesystem::path scratch(const std::string& name) {
  struct Folders {
    std::vector<std::filesystem::path> made;
    ~Folders() {
      if (std::getenv("RCRS_KEEP_SCRATCH") != nullptr) return;
      std::error_code ec;
      for (const auto& d : made) std::filesystem::remove_all(d, ec);
    }
  };
  static Folders folders;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("rcrs-replay-test-" + std::to_string(::getpid()) + "-" + std::string(info->test_suite_name()) +
              "-" + info->name() + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  folders.made.push_back(dir);
  return dir;
}

/// An archive entry: its name and bytes.
struct Record {
  std::string name;
  std::string data;
};

/// Every entry of a 7z archive, in order.
inline std::vector<Record> read_records(const std::filesystem::path& file) {
  std::vector<Record> out;
  archive* a = archive_read_new();
  archive_read_support_format_7zip(a);
  if (archive_read_open_filename(a, file.c_str(), 1 << 16) != ARCHIVE_OK) {
    ADD_FAILURE() << "cannot open " << file << ": " << archive_error_string(a);
    archive_read_free(a);
    return out;
  }
  archive_entry* e = nullptr;
  while (archive_read_next_header(a, &e) == ARCHIVE_OK) {
    Record r{archive_entry_pathname(e), std::string(static_cast<std::size_t>(archive_entry_size(e)), '\0')};
    if (!r.data.empty()) archive_read_data(a, r.data.data(), r.data.size());
    out.push_back(std::move(r));
  }
  archive_read_free(a);
  return out;
}

/// Writes entries as a 7z archive.
inline void write_records(const std::filesystem::path& file, const std::vector<Record>& records) {
  archive* a = archive_write_new();
  archive_write_set_format_7zip(a);
  ASSERT_EQ(archive_write_open_filename(a, file.c_str()), ARCHIVE_OK) << archive_error_string(a);
  for (const Record& r : records) {
    archive_entry* e = archive_entry_new();
    archive_entry_set_pathname(e, r.name.c_str());
    archive_entry_set_size(e, static_cast<la_int64_t>(r.data.size()));
    archive_entry_set_filetype(e, AE_IFREG);
    archive_entry_set_perm(e, 0644);
    archive_write_header(a, e);
    archive_write_data(a, r.data.data(), r.data.size());
    archive_entry_free(e);
  }
  archive_write_close(a);
  archive_write_free(a);
}

/// The fixture re-packed with `edit` applied to each record (return nullopt to leave a record out).
inline std::filesystem::path repacked(const std::filesystem::path& dir,
                                      const std::function<std::optional<Record>(Record)>& edit) {
  std::vector<Record> out;
  for (Record& r : read_records(fixture_log()))
    if (auto e = edit(std::move(r))) out.push_back(std::move(*e));
  const auto file = dir / "rescue.log.7z";
  write_records(file, out);
  return file;
}

/// The whole content of a file.
inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace rcrs::replay::test
