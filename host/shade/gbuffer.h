#pragma once
// G-buffer channels by role, mapped by name, never by position: OpenEXR keeps a part's channels
// sorted by name and readers may reorder them, so a position says nothing about the role.
#include <array>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exr_image.h"

extern "C" {
#include "shared/model.h"
}

namespace facet {

// Roles (FACET_ROLE_LIST of shared/model.h, shared with the shading kernel) and their component
// counts. normal is required, and position unless depth (with a camera matrix in the scene) or a
// view direction stands in for it; the others are optional.
#define FACET_ROLE_HOST_(e, host, s, components) host = FACET_ROLE_##e,
enum class Role { FACET_ROLE_LIST(FACET_ROLE_HOST_) };
#undef FACET_ROLE_HOST_
struct RoleInfo {
  Role role;
  const char* name;  // as channel overrides and scene files spell it
  int components;
  bool required;
};
const std::vector<RoleInfo>& roles();
const char* role_name(Role r);  // as channel overrides and scene files spell it

// Channel names per role component: a preset, with overrides.
struct ChannelMap {
  std::map<Role, std::vector<std::string>> names;
  // Roles whose names came from an override (the command line, a scene's channels.overrides): the
  // user asked for these channels, so a file without them is an error even for an optional role.
  std::set<Role> overridden;
};
// Presets: "blender" (ViewLayer.Normal.X, ...), "generic" (N.X, P.X, material.X, roughness.X,
// diffuse.R, specular.R), "pbrt" (pbrt-v4's G-buffer film: N.X, P.X, Albedo.R).
ChannelMap channel_preset(const std::string& name);
// Maps role ("normal") to channels ("N.X,N.Y,N.Z", one name per component); throws
// std::invalid_argument saying what is wrong ("role normal takes 3 channel names").
void override_channels(ChannelMap& map, const std::string& role, const std::string& channels);
// The same from one "ROLE=CHANNEL[,CHANNEL...]" ("roughness=ViewLayer.roughness.X"); throws
// FieldError "channel override" quoting spec.
void apply_channel_override(ChannelMap& map, const std::string& spec);

// The planes of one frame, in float, one vector per role component; absent optional roles are empty.
struct GBuffer {
  int width = 0, height = 0;
  PixelWindow window;  // of every part and pass file (they must agree), kept in the output
  std::map<Role, std::vector<std::vector<float>>> planes;
  std::vector<std::string> warnings;  // what the reader filled in (no material channel: id 1)
  bool has(Role r) const { return planes.count(r) > 0; }
  size_t pixels() const { return size_t(width) * height; }
  size_t bytes() const {  // of the decoded planes
    size_t n = 0;
    for (const auto& [role, ps] : planes) n += ps.size() * pixels() * sizeof(float);
    return n;
  }
};

// A frame refused before it is read: its header declares more decoded data than the budget.
struct OverBudget : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads the mapped channels of an EXR (every subimage is searched). A missing channel of a
// required or overridden role throws, naming the file, the role, the channel, what the map
// expects and the channels found; a preset's optional role that is absent is left out.
// max_bytes (0: none) bounds the decoded planes: a file whose header declares more is refused
// before anything is allocated (OverBudget, naming the file, its size and the budget).
GBuffer read_gbuffer(const std::filesystem::path& path, const ChannelMap& map, size_t max_bytes = 0);

// The same over several files (one EXR per pass): each channel comes from the first file that
// has it; every file must have the same size.
GBuffer read_gbuffer(const std::vector<std::filesystem::path>& paths, const ChannelMap& map, size_t max_bytes = 0);

}  // namespace facet
