#pragma once
// How a frame is shaded: what its programs are specialized to, as a SurfaceKey from which the
// lights' and the environment's program keys are made by adding defines, and its launches: one
// for a scene of one model, one per model for a scene that mixes models, over that model's pixels
// (a per-pixel choice of model is a switch, which PoCL's loop vectorizer does not if-convert:
// docs/pocl.md, "Loops and switches").
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cl/program_cache.h"
#include "shade/gbuffer.h"
#include "shade/scene.h"

namespace facet {

// The specialization of a surface program (kernels/surface.h, specialize.h): FACET_NDF,
// FACET_MASKING and FACET_FRESNEL when its materials share one model, FACET_SHADE_COMPENSATE when
// one has Kulla-Conty's lobe, FACET_CHANNELS for the roles of a frame. Empty when generic.
struct SurfaceKey {
  Defines defines;
  std::string models;    // "ggx/smith/schlick; Kulla-Conty", or the launch per model
  std::string channels;  // the optional roles fixed by FACET_CHANNELS ("" when not fixed)
  // The program `source` specialized to this surface, with `more` defines added after its own.
  ProgramKey program(const std::string& source, const Defines& more = {}) const;
};

// The scene's materials grouped by model (ndf, masking, Fresnel), in id order.
struct ModelGroup {
  std::string label;
  std::vector<int> ids;
};
std::vector<ModelGroup> model_groups(const std::map<int, Material>& materials);

// The roles g has, as the bit set FACET_CHANNELS (1 << FACET_ROLE_*).
int channel_bits(const GBuffer& g);

// The key for materials and, when g is given, the roles of that frame (without, they stay the
// kernels' run-time bits). Generic: no defines at all.
SurfaceKey surface_key(const std::map<int, Material>& materials, const GBuffer* g, bool specialized);

// One launch: the key of its materials and its pixels (index empty: every pixel of the frame).
struct SurfaceLaunch {
  SurfaceKey key;
  std::vector<uint32_t> index;
};

// The launches of a frame. Pixels of no scene material (background, unknown and non-finite ids)
// go with the first model; the kernel gives them their status.
std::vector<SurfaceLaunch> plan_launches(const std::map<int, Material>& materials, const GBuffer& g, bool specialized);

}  // namespace facet
