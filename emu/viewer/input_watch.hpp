// Whether the files a scene is made of (the scene, its patches, its textures) have changed on
// disk since they were last read: their modification times and sizes, compared by path, so an
// editor that writes a new file and renames it over the old is seen too.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace fb76 {

class InputWatch {
 public:
  explicit InputWatch(std::filesystem::path scene);
  // Takes the files as they are now (after a read of the scene, good or bad).
  void take();
  bool changed() const;

 private:
  struct Seen {
    std::filesystem::path path;
    std::int64_t modified = 0;  // nanoseconds, -1 when the file is missing
    std::int64_t size = -1;
  };
  static Seen look(const std::filesystem::path& path);

  std::filesystem::path scene_;
  std::vector<Seen> seen_;
};

}  // namespace fb76
