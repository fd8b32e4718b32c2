#pragma once
// What makes the courtyard look lived in: banners on the walls, a swinging sign, a weather vane
// on the arcade roof, torch holders under the demo's torches. The sign and the vane carry node
// animations ("sign_swing", "weather_vane").

#include "scene_builder.h"

namespace gnomon::courtyard {

/// Cloth banners (open, double-sided grids) hanging from poles on brackets.
void addBanners(SceneBuilder& b, int root);

/// A hanging sign on the south wall; animation "sign_swing" (3.2 s loop) rocks it about its
/// bracket.
void addHangingSign(SceneBuilder& b, int root);

/// A weather vane on the arcade roof; animation "weather_vane" (20 s loop) turns its arrow
/// about the post as the wind veers.
void addWeatherVane(SceneBuilder& b, int root);

/// Wall brackets with cups, each just below a torch light of the walkthrough's light rig
/// ((3.2, 3.2, 18.4) and (-7.5, 3.2, -18.3)), so the lights sit above solid holders.
void addTorchHolders(SceneBuilder& b, int root);

}  // namespace gnomon::courtyard
