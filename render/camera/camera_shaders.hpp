// GLSL sources of the camera renderer: the scene program (static tiles and instanced actors,
// one lighting model: ambient + sun, wet-road sky reflection, headlights and street lights
// at night, signal lamps from the live states, exponential fog, rain streaks; writes colour
// and the semantic class) and the sky program (gradient, sun, clouds; drawn where nothing is).
#pragma once

namespace sd {

extern const char* const kSceneVertexShader;
extern const char* const kSceneFragmentShader;
extern const char* const kSkyVertexShader;
extern const char* const kSkyFragmentShader;

}  // namespace sd
