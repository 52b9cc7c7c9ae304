#pragma once
// Backgrounds behind rendered dataset objects: plain colours, random crops of real photographs
// (scripts/fetch-assets.sh fetches some from Debian packages), or a mix of both.
#include <random>
#include <string>
#include <vector>

#include "geometry/image_io.h"

namespace meshinv::dataset {

enum class BackgroundKind { plain, photos, mixed };

// "plain", "photos" or "mixed"; throws meshinv::Error listing the choices otherwise.
BackgroundKind parse_background_kind(const std::string& text);

class Backgrounds {
 public:
  // Reads every photo once (expensive: full-size decodes). Throws meshinv::Error naming the file
  // for an unreadable one, or if `kind` needs photos and there are none.
  Backgrounds(BackgroundKind kind, const std::vector<std::string>& photo_files);

  // A size × size RGB background: plain (a uniform random colour), or a random square crop of a
  // random photo (side 30–100 % of its shorter side, mirrored half the time) resampled
  // bilinearly; mixed picks either with equal odds. `description` says which.
  Image draw(int size, std::mt19937& rng, std::string* description = nullptr) const;

  size_t photo_count() const { return photos_.size(); }

 private:
  BackgroundKind kind_;
  std::vector<Image> photos_;
  std::vector<std::string> names_;
};

// The image files (png, jpg, jpeg) under `folder`, recursively, sorted; none if it is absent.
std::vector<std::string> find_background_photos(const std::string& folder);

}  // namespace meshinv::dataset
