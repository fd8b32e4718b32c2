// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// Diffuse shading of one tile, N pixels of a row at a time: interpolated vertex colour times
// (ambient + sum over lights of colour * visible * max(0, N.L)), then tone mapping with the
// previous frame's range and sRGB encoding (shade/tone_map.h), one streamed store per N pixels.
// Barycentrics come from the 3D hit, so interpolation is perspective-correct. Every lane runs the
// scalar expression's operations in order, so all widths agree bit for bit.

template <int N>
void shadeRows(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using M = typename S::M;
    // Background: a dark blue-grey, opaque, so the PNG reads as a picture in any viewer.
    constexpr std::uint32_t kBackground = 26u | 30u << 8 | 40u << 16 | 255u << 24;

    const std::uint32_t stride = s.stride;
    const std::size_t tilePixels = std::size_t(stride) * frame.eyeGrid->tileSize();
    const int w = int(rect.x1 - rect.x0), h = int(rect.y1 - rect.y0);
    const TriangleInput& in = *frame.triangles;
    const float* colors = reinterpret_cast<const float*>(in.colors);
    const float* normals = reinterpret_cast<const float*>(in.normals);
    const float ambient = frame.options->ambient;
    const float lo = frame.range.min;
    const float scale = 1.0f / std::max(frame.range.max - frame.range.min, 1e-12f);
    std::uint8_t* color = frame.output->color;
    const std::size_t lightCount = frame.lights.size();
    const I lane = S::laneIndex();
    F minIntensity = S::splat(s.minIntensity), maxIntensity = S::splat(s.maxIntensity);

    // Linear [0, 1] (clamped; NaN to 0) to its 8-bit sRGB level (shade/tone_map.h).
    auto encode = [&](F linear) {
        // S::max(0, v) is 0 < v ? v : 0, so NaN goes to 0; each is one instruction (the nested
        // select compiled to two compares and two blends).
        const F x = S::min(S::max(S::splat(0.0f), linear), S::splat(1.0f));
        return S::toInt(srgbLevelPlusHalf(x, S::sqrt(S::sqrt(x))));
    };

    for (int y = 0; y < h; ++y) {
        for (int lx = 0; lx < w; lx += N) {
            const std::uint32_t p = std::uint32_t(y) * stride + std::uint32_t(lx);
            const int count = w - lx < N ? w - lx : N;
            std::uint8_t* o = color
                                  ? color + 4 * (std::size_t(int(rect.y0) + y) * frame.view->width +
                                                 rect.x0 + std::size_t(lx))
                                  : nullptr;
            const U ids = S::load(s.tri.data() + p);
            const M surface = S::firstLanes(count) & S::ne(ids, S::splat(kNoTriangle));
            if (!S::anyOf(surface)) {
                if (o) S::streamFirst(o, U{} + kBackground, count);
                continue;
            }
            // Lanes without a surface read another lane's data and are never used. The corner
            // attributes are loaded once per distinct triangle of the N pixels while they hold
            // up to four, else gathered (simd/lane_groups.inl: the count measured best here):
            // the same values, so the same bits.
            const LaneGroups<N, 4> tris(ids, surface);
            auto corner = [&](const float* attribute, int k) {
                return tris.field(attribute, 9, k);
            };
            const F b1 = S::load(s.bary1.data() + p), b2 = S::load(s.bary2.data() + p);
            const F b0 = (1.0f - b1) - b2;
            // A corner attribute at the pixel. A triangle whose three corners are equal (most
            // of the courtyard's normals: flat-shaded boxes) takes corner 0 as it is: that is
            // the interpolation's exact value, which the rounded one only approximates. Decided
            // per lane, so all widths agree; when the N pixels hold one triangle, once, with no
            // vector arithmetic (the interpolated normal was a fifth of this kernel's time).
            auto attribute = [&](const float* a, F(&out)[3]) {
                if (tris.single()) {
                    const float* k = a + 9 * std::size_t(tris.first());
                    if (k[0] == k[3] && k[1] == k[4] && k[2] == k[5] && k[0] == k[6] &&
                        k[1] == k[7] && k[2] == k[8]) {
                        for (int c = 0; c < 3; ++c)
                            out[c] = S::splat(k[c]);
                        return true;
                    }
                }
                I flat = lane == lane;
                F k0[3];
                for (int c = 0; c < 3; ++c) {
                    k0[c] = corner(a, c);
                    const F k1 = corner(a, 3 + c), k2 = corner(a, 6 + c);
                    flat &= I(k0[c] == k1) & I(k0[c] == k2);
                    out[c] = (b0 * k0[c] + b1 * k1) + b2 * k2;
                }
                for (int c = 0; c < 3; ++c)
                    out[c] = flat ? k0[c] : out[c];
                return false;
            };
            F albedo[3], n[3];
            if (colors)
                attribute(colors, albedo);
            else
                albedo[0] = albedo[1] = albedo[2] = S::splat(1.0f);
            n[0] = S::load(s.normalX.data() + p);
            n[1] = S::load(s.normalY.data() + p);
            n[2] = S::load(s.normalZ.data() + p);
            if (normals) {
                F sn[3];
                const bool uniform = attribute(normals, sn);
                F len;
                if (uniform) {  // the same length in every lane: one scalar square root
                    const float x = S::lane(sn[0], 0), y = S::lane(sn[1], 0), z = S::lane(sn[2], 0);
                    len = S::splat(std::sqrt((x * x + y * y) + z * z));
                } else {
                    len = S::sqrt((sn[0] * sn[0] + sn[1] * sn[1]) + sn[2] * sn[2]);
                }
                // The shading normal is flipped to the side the eye sees, like the geometric one.
                const I flip = ((sn[0] * n[0] + sn[1] * n[1]) + sn[2] * n[2]) < 0.0f;
                const I use = len > 0.0f;
                // One division for the three components (the selects evaluate both sides, so
                // -sn / len and sn / len were six).
                const F inv = uniform ? S::splat(1.0f / S::lane(len, 0)) : 1.0f / len;
                const F signedInv = flip ? -inv : inv;
                for (int c = 0; c < 3; ++c)
                    n[c] = use ? sn[c] * signedInv : n[c];
            }
            F irradiance[3] = {S::splat(ambient), S::splat(ambient), S::splat(ambient)};
            const F px = S::load(s.pointX.data() + p), py = S::load(s.pointY.data() + p),
                    pz = S::load(s.pointZ.data() + p);
            for (std::size_t l = 0; l < lightCount; ++l) {
                const std::uint8_t* litRow = s.lit.data() + l * tilePixels + p;
                U lit;
                if constexpr (N == 1) {
                    lit = litRow[0];
                } else {
                    for (int i = 0; i < N; ++i)
                        lit[i] = litRow[i];
                }
                const M on = S::ne(lit, S::splat(0u));
                if (!S::anyOf(on)) continue;
                const Light& light = frame.lights[l];
                F toLight[3];
                if (light.type == LightType::kDirectional) {
                    const glm::vec3 d = -glm::normalize(light.direction);
                    for (int c = 0; c < 3; ++c)
                        toLight[c] = S::splat(d[c]);
                } else {
                    const F dx = light.position.x - px, dy = light.position.y - py,
                            dz = light.position.z - pz;
                    const F inv = 1.0f / S::sqrt((dx * dx + dy * dy) + dz * dz);
                    toLight[0] = dx * inv, toLight[1] = dy * inv, toLight[2] = dz * inv;
                }
                // Hard shadows are 0 or 255; a soft light's value is its visible fraction,
                // which scales its intensity (1 exactly for 255, so hard shading is unchanged).
                const F visible = S::select(S::eq(lit, S::splat(255u)), S::splat(1.0f),
                                            S::toFloat(I(lit)) * (1.0f / 255.0f));
                const F cosine = (n[0] * toLight[0] + n[1] * toLight[1]) + n[2] * toLight[2];
                const F weight = visible * S::max(S::splat(0.0f), cosine);
                for (int c = 0; c < 3; ++c)
                    irradiance[c] =
                        S::select(on, irradiance[c] + light.color[c] * weight, irradiance[c]);
            }
            F c[3];
            for (int k = 0; k < 3; ++k)
                c[k] = albedo[k] * irradiance[k];
            const F cMin = S::min(c[0], S::min(c[1], c[2]));
            const F cMax = S::max(c[0], S::max(c[1], c[2]));
            minIntensity = S::select(surface, S::min(minIntensity, cMin), minIntensity);
            maxIntensity = S::select(surface, S::max(maxIntensity, cMax), maxIntensity);
            if (o) {
                const I rgba = encode((c[0] - lo) * scale) | encode((c[1] - lo) * scale) << 8 |
                               encode((c[2] - lo) * scale) << 16 | std::int32_t(255u << 24);
                const I pixel = S::select(surface, rgba, I{} + std::int32_t(kBackground));
                S::streamFirst(o, pixel, count);
            }
        }
    }
    S::streamFence();  // the image's streamed lines, before the tile's task completes
    float lowest = s.minIntensity, highest = s.maxIntensity;
    for (int i = 0; i < N; ++i) {
        lowest = std::min(lowest, S::lane(minIntensity, i));
        highest = std::max(highest, S::lane(maxIntensity, i));
    }
    s.minIntensity = lowest;
    s.maxIntensity = highest;
}
