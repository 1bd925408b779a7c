// Tone maps from scene-referred linear colour to display-referred linear colour (the target's
// sRGB encoding follows), shared by the scene's PBR shading and the sky.

// ACES filmic, Stephen Hill's fit of the RRT and ODT (the Khronos Sample Viewer's TONEMAP_ACES):
// into ACES's AP1 space with the RRT's saturation, the fitted curve, back to linear sRGB.
vec3 bv_tone_map_aces(vec3 color)
{
    const mat3 to_ap1 = mat3(0.59719, 0.07600, 0.02840,
                             0.35458, 0.90834, 0.13383,
                             0.04823, 0.01566, 0.83777);
    const mat3 from_ap1 = mat3(1.60475, -0.10208, -0.00327,
                               -0.53108, 1.10813, -0.07276,
                               -0.07367, -0.00605, 1.07602);
    vec3 v = to_ap1 * color;
    v = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
    return clamp(from_ap1 * v, 0.0, 1.0);
}

// Khronos PBR Neutral tone mapping (Khronos 3D Commerce, 2024): colours up to 0.76 pass
// unchanged, so base colours render as authored; brighter ones roll off toward white.
vec3 bv_tone_map_neutral(vec3 color)
{
    const float start = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < start) {
        return color;
    }
    const float d = 1.0 - start;
    float new_peak = 1.0 - d * d / (peak + d - start);
    color *= new_peak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(color, vec3(new_peak), g);
}

// AgX (Troy Sobotka's), in the form Blender, Filament, three.js and the Sample Viewer share: into
// Rec. 2020 and AgX's inset space, a log2 window of 16.5 stops around mid grey, the sigmoid's
// polynomial fit, then the outset and back to linear sRGB (the "base" look: no punch).
vec3 bv_tone_map_agx(vec3 color)
{
    const mat3 srgb_to_rec2020 = mat3(0.6274, 0.0691, 0.0164,
                                      0.3293, 0.9195, 0.0880,
                                      0.0433, 0.0113, 0.8956);
    const mat3 rec2020_to_srgb = mat3(1.6605, -0.1246, -0.0182,
                                      -0.5876, 1.1329, -0.1006,
                                      -0.0728, -0.0083, 1.1187);
    const mat3 inset = mat3(0.856627153315983, 0.137318972929847, 0.11189821299995,
                            0.0951212405381588, 0.761241990602591, 0.0767994186031903,
                            0.0482516061458583, 0.101439036467562, 0.811302368396859);
    const mat3 outset = mat3(1.1271005818144368, -0.1413297634984383, -0.14132976349843826,
                             -0.11060664309660323, 1.157823702216272, -0.11060664309660294,
                             -0.016493938717834573, -0.016493938717834257, 1.2519364065950405);
    const float min_ev = -12.47393, max_ev = 4.026069;
    vec3 x = inset * (srgb_to_rec2020 * color);
    x = clamp((log2(max(x, 1e-10)) - min_ev) / (max_ev - min_ev), 0.0, 1.0);
    vec3 x2 = x * x, x4 = x2 * x2;
    x = 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
    x = pow(max(outset * x, 0.0), vec3(2.2));
    return clamp(rec2020_to_srgb * x, 0.0, 1.0);
}

// The variant's tone map: TONE_MAP_ACES, _AGX or _NONE (clamped), else PBR Neutral.
vec3 bv_tone_map(vec3 color)
{
#if defined(TONE_MAP_ACES)
    return bv_tone_map_aces(color);
#elif defined(TONE_MAP_AGX)
    return bv_tone_map_agx(color);
#elif defined(TONE_MAP_NONE)
    return clamp(color, 0.0, 1.0);
#else
    return bv_tone_map_neutral(color);
#endif
}
