#include "reference/ReferenceRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/Evaluate.h"
#include "reference/EnvironmentIntegrals.h"
#include "reference/ReferenceShading.h"
#include "reference/ShadowRays.h"
#include "reference/TextureSampling.h"
#include "reference/TriangleBvh.h"
#include "scene/Transform.h"

namespace shadelab::reference {
namespace {

using glm::dvec3;

struct Ray {
    dvec3 origin, direction;
};

// The ray against one triangle, in front of the ray's origin only.
bool intersect(const Ray& ray, const dvec3& p0, const dvec3& p1, const dvec3& p2, double& t,
               dvec3& barycentric) {
    return intersectTriangle(ray.origin, ray.direction, {p0, p1, p2}, t, barycentric) && t > 0.0;
}

struct PixelHit {
    double t = std::numeric_limits<double>::infinity(); // window depth of the nearest hit
    int object = -1;
    std::size_t triangle = 0; // index of the first of its three indices
    dvec3 barycentric{0.0};
    // Pixels from the centre to the nearest edge of its triangle, where the GPU may have
    // clipped that triangle; infinite otherwise.
    double edgeDistance = std::numeric_limits<double>::infinity();
};

// A vertex in GL window coordinates (y up), as the rasteriser sees it.
struct ScreenVertex {
    double x = 0, y = 0; // snapped to 1/256 pixel
    double depth = 0;    // window z in [0, 1]
    double inverseW = 0; // for perspective-correct interpolation
    bool inFront = false;
};

ScreenVertex toWindow(const glm::vec4& clip, int width, int height) {
    ScreenVertex v;
    if (clip.w <= 1e-6f) {
        return v;
    }
    // The viewport transform in float, as the GPU computes it, then the subpixel snap.
    const float x = (clip.x / clip.w + 1.0f) * 0.5f * static_cast<float>(width);
    const float y = (clip.y / clip.w + 1.0f) * 0.5f * static_cast<float>(height);
    v.x = std::round(static_cast<double>(x) * 256.0) / 256.0;
    v.y = std::round(static_cast<double>(y) * 256.0) / 256.0;
    v.depth = 0.5 * (static_cast<double>(clip.z) / clip.w + 1.0);
    v.inverseW = 1.0 / static_cast<double>(clip.w);
    v.inFront = true;
    return v;
}

// The top-left rule in GL's y-up window space, for an edge a->b of a counter-clockwise
// triangle: left edges run downwards, top edges run leftwards.
bool ownsEdge(const ScreenVertex& a, const ScreenVertex& b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    return dy < 0.0 || (dy == 0.0 && dx < 0.0);
}

void rasterise(const ScreenVertex* const v[3], int object, std::size_t triangle, int width,
               int height, std::vector<PixelHit>& hits) {
    const double area =
        (v[1]->x - v[0]->x) * (v[2]->y - v[0]->y) - (v[2]->x - v[0]->x) * (v[1]->y - v[0]->y);
    if (area == 0.0) {
        return; // no pixel centre is strictly inside a degenerate triangle
    }
    // Walk the corners counter-clockwise; `corner[k]` keeps each corner's original index.
    const int corner[3] = {0, area > 0 ? 1 : 2, area > 0 ? 2 : 1};
    const ScreenVertex* c[3] = {v[corner[0]], v[corner[1]], v[corner[2]]};
    const double signedArea = std::abs(area);
    const double minX = std::min({c[0]->x, c[1]->x, c[2]->x});
    const double maxX = std::max({c[0]->x, c[1]->x, c[2]->x});
    const double minY = std::min({c[0]->y, c[1]->y, c[2]->y});
    const double maxY = std::max({c[0]->y, c[1]->y, c[2]->y});
    const int x0 = std::max(0, static_cast<int>(std::floor(minX - 0.5)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(maxX - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor(minY - 0.5)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(maxY - 0.5)));
    const bool owns[3] = {ownsEdge(*c[1], *c[2]), ownsEdge(*c[2], *c[0]), ownsEdge(*c[0], *c[1])};
    // A triangle reaching outside the viewport is clipped by the GPU, whose new corners are
    // rounded floats; only such triangles' edges can move, so only they record a distance.
    bool mayBeClipped = false;
    for (const ScreenVertex* corner3 : c) {
        mayBeClipped = mayBeClipped || corner3->x < 0 || corner3->y < 0 || corner3->x > width ||
                       corner3->y > height || corner3->depth < 0 || corner3->depth > 1;
    }
    for (int yUp = y0; yUp <= y1; ++yUp) {
        const double py = yUp + 0.5;
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5;
            double lambda[3], nearestEdge = std::numeric_limits<double>::infinity();
            bool inside = true;
            for (int k = 0; k < 3 && inside; ++k) {
                // Edge opposite corner k; positive inside a counter-clockwise triangle.
                const ScreenVertex& a = *c[(k + 1) % 3];
                const ScreenVertex& b = *c[(k + 2) % 3];
                const double e = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
                inside = e > 0.0 || (e == 0.0 && owns[k]);
                lambda[k] = e / signedArea;
                if (mayBeClipped) {
                    nearestEdge = std::min(nearestEdge, e / std::hypot(b.x - a.x, b.y - a.y));
                }
            }
            if (!inside) {
                continue;
            }
            const double depth =
                lambda[0] * c[0]->depth + lambda[1] * c[1]->depth + lambda[2] * c[2]->depth;
            const int row = height - 1 - yUp; // PNG rows run top-down
            PixelHit& hit = hits[static_cast<std::size_t>(row * width + x)];
            if (!(depth < hit.t)) {
                continue; // GL_LESS: the first of two equal depths stays
            }
            // Screen-space weights made perspective-correct, then put back in vertex order.
            double perspective[3], sum = 0.0;
            for (int k = 0; k < 3; ++k) {
                perspective[k] = lambda[k] * c[k]->inverseW;
                sum += perspective[k];
            }
            dvec3 barycentric(0.0);
            for (int k = 0; k < 3; ++k) {
                barycentric[corner[k]] = perspective[k] / sum;
            }
            hit = {depth, object, triangle, barycentric, nearestEdge};
        }
    }
}

template <typename RayThrough>
void castRays(const RayThrough& rayThrough, const dvec3& p0, const dvec3& p1, const dvec3& p2,
              int object, std::size_t triangle, int width, int height, std::vector<PixelHit>& hits,
              const glm::dmat4& viewProjection) {
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            double t = 0.0;
            dvec3 barycentric;
            if (!intersect(rayThrough(x + 0.5, y + 0.5), p0, p1, p2, t, barycentric)) {
                continue;
            }
            // Compare in window depth, as rasterised triangles are compared.
            const dvec3 p = barycentric[0] * p0 + barycentric[1] * p1 + barycentric[2] * p2;
            const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
            const double depth = 0.5 * (clip.z / clip.w + 1.0);
            PixelHit& hit = hits[static_cast<std::size_t>(y * width + x)];
            if (depth < hit.t) {
                // Rays are only cast for triangles that cross the eye plane; treat their
                // edges as far, since no clipper of ours could predict the GPU's there.
                hit = {depth, object, triangle, barycentric, 1.0};
            }
        }
    }
}

// Every pixel within shadowBandPixels (Chebyshev distance) of a pixel on which another set of
// lights is blocked: there a filtered shadow map may legitimately differ from the exact rule.
void markShadowBoundaries(ReferenceImage& out) {
    const int width = out.image.width(), height = out.image.height();
    const auto at = [width](int x, int y) { return static_cast<std::size_t>(y * width + x); };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::uint8_t mask = out.shadowed[at(x, y)];
            if (x + 1 < width && out.shadowed[at(x + 1, y)] == mask &&
                (y + 1 == height || out.shadowed[at(x, y + 1)] == mask)) {
                continue; // no boundary between this pixel and its right or lower neighbour
            }
            for (int dy = -shadowBandPixels; dy <= shadowBandPixels + 1; ++dy) {
                for (int dx = -shadowBandPixels; dx <= shadowBandPixels + 1; ++dx) {
                    const int px = x + dx, py = y + dy;
                    if (px >= 0 && py >= 0 && px < width && py < height) {
                        out.nearShadowBoundary[at(px, py)] = true;
                    }
                }
            }
        }
    }
}

} // namespace

ReferenceImage renderReference(const scene::Scene& scene, scene::ImageSize size,
                               double timeSeconds) {
    const int width = size.width, height = size.height;
    const scene::CameraState camera =
        scene::computeCameraState(scene.camera.desc(), size.aspectRatio());
    const glm::dmat4 viewProjection = glm::dmat4(camera.projection) * glm::dmat4(camera.view);
    const glm::dmat4 inverseViewProjection = glm::inverse(viewProjection);
    // Each object's model matrix at time t, once: shading, lights and visibility all use it.
    const std::vector<glm::mat4> models = scene.worldMatrices(timeSeconds);
    // Exact shadow rays, only where a light casts shadows: otherwise the old rule, exactly.
    const std::optional<ShadowRays> shadows =
        scene.castsShadows() ? std::optional<ShadowRays>(std::in_place, scene, models)
                             : std::nullopt;
    const std::optional<EnvironmentIntegrals> environment =
        scene.environmentLightOn()
            ? std::optional<EnvironmentIntegrals>(std::in_place, *scene.sky,
                                                  scene.environmentLight->intensity)
            : std::nullopt;
    const LightingContext ctx{placeLights(scene, models), dvec3(camera.eye),
                              dvec3(scene.lights.ambient()), shadows ? &*shadows : nullptr,
                              environment ? &*environment : nullptr};
    const bool srgb = scene.colorSpace == scene::ColorSpace::Srgb;

    // Rays through pixel centres; row 0 is the top of the image.
    auto rayThrough = [&](double px, double py) {
        const double ndcX = 2.0 * px / width - 1.0;
        const double ndcY = 1.0 - 2.0 * py / height;
        const glm::dvec4 nearPoint = inverseViewProjection * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
        const glm::dvec4 farPoint = inverseViewProjection * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
        const dvec3 a = dvec3(nearPoint) / nearPoint.w, b = dvec3(farPoint) / farPoint.w;
        return Ray{a, glm::normalize(b - a)};
    };

    // Every object's vertices in world space, as the vertex stage computes them.
    std::vector<std::vector<WorldVertex>> worldVertices(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh) {
            continue; // a group draws nothing
        }
        const glm::dmat4 model(models[o]);
        const glm::dmat3 normalMatrix(scene::normalMatrix(models[o]));
        const glm::dvec2 uvScale(object.texture.uvScale);
        for (const geometry::Vertex& v : object.mesh->vertices) {
            worldVertices[o].push_back({dvec3(model * glm::dvec4(dvec3(v.position), 1.0)),
                                        glm::normalize(normalMatrix * dvec3(v.normal)),
                                        glm::dmat3(model) * dvec3(v.tangent),
                                        glm::dvec2(v.uv) * uvScale});
        }
    }

    // Visibility. The ray through a pixel centre hits a triangle exactly when the centre lies
    // inside the triangle's projection, so coverage is decided in window space, the way GL
    // decides it: vertices in float, snapped to 1/256 pixel (8 subpixel bits), and the
    // top-left rule for a centre that lies exactly on an edge. Only then do pixels on an edge
    // shared by two triangles go to the same triangle as on the GPU, which matters wherever
    // the colour jumps there (flat shading).
    const glm::mat4 viewProjectionF = camera.projection * camera.view;
    std::vector<PixelHit> hits(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh) {
            continue;
        }
        const glm::mat4& model = models[o];
        std::vector<ScreenVertex> screen;
        screen.reserve(object.mesh->vertices.size());
        for (const geometry::Vertex& v : object.mesh->vertices) {
            screen.push_back(
                toWindow(viewProjectionF * (model * glm::vec4(v.position, 1.0f)), width, height));
        }
        const auto& indices = object.mesh->indices;
        const auto& verts = worldVertices[o];
        for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
            const ScreenVertex* s3[3] = {&screen[indices[i]], &screen[indices[i + 1]],
                                         &screen[indices[i + 2]]};
            if (s3[0]->inFront && s3[1]->inFront && s3[2]->inFront) {
                rasterise(s3, static_cast<int>(o), i, width, height, hits);
            } else {
                // A triangle reaching behind the eye would need clipping; test its rays instead.
                castRays(rayThrough, verts[indices[i]].position, verts[indices[i + 1]].position,
                         verts[indices[i + 2]].position, static_cast<int>(o), i, width, height,
                         hits, viewProjection);
            }
        }
    }

    // Shading, once per pixel for Phong; per vertex or per face for the others.
    ReferenceImage out{io::Image(width, height), std::vector<int>(hits.size(), -1),
                       std::vector<bool>(hits.size(), false),
                       std::vector<std::uint8_t>(hits.size(), 0),
                       std::vector<bool>(hits.size(), false)};
    const dvec3 background = lighting::toDisplay(dvec3(scene.background), srgb);
    auto quantise = [](const dvec3& c) {
        return io::Rgba{static_cast<std::uint8_t>(std::lround(255.0 * c.r)),
                        static_cast<std::uint8_t>(std::lround(255.0 * c.g)),
                        static_cast<std::uint8_t>(std::lround(255.0 * c.b)), 255};
    };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const PixelHit& hit = hits[static_cast<std::size_t>(y * width + x)];
            if (hit.object < 0) {
                if (scene.sky) {
                    const dvec3 d = rayThrough(x + 0.5, y + 0.5).direction;
                    out.image.set(x, y,
                                  quantise(lighting::toDisplay(skyColor(*scene.sky, d), srgb)));
                } else {
                    out.image.set(x, y, quantise(background));
                }
                continue;
            }
            const scene::Object& object = scene.objects[static_cast<std::size_t>(hit.object)];
            const auto& indices = object.mesh->indices;
            const auto& verts = worldVertices[static_cast<std::size_t>(hit.object)];
            const WorldVertex* v[3] = {&verts[indices[hit.triangle]],
                                       &verts[indices[hit.triangle + 1]],
                                       &verts[indices[hit.triangle + 2]]};
            const dvec3& b = hit.barycentric;
            const ShadedPixel shaded = shadePixel(ctx, object, v, b);
            // Emission joins the displayed colour (shaders/surface.frag, the maps section).
            const dvec3 shown =
                glm::clamp(glm::clamp(shaded.color, 0.0, 1.0) + shaded.emitted, 0.0, 1.0);
            out.image.set(x, y, quantise(lighting::toDisplay(shown, srgb)));
            out.shadowed[static_cast<std::size_t>(y * width + x)] = shaded.blocked;
            out.objectIds[static_cast<std::size_t>(y * width + x)] = hit.object;
            // In flat shading the colour jumps across every edge. A centre this close to the
            // edge of a clipped triangle is owned by whichever triangle the GPU's float
            // clipping and 1/256-pixel snapping favour, which no reference predicts exactly,
            // so it is not compared.
            out.edgeAmbiguous[static_cast<std::size_t>(y * width + x)] =
                object.material.shading == lighting::Shading::Flat &&
                hit.edgeDistance < flatEdgeMargin;
        }
    }
    markShadowBoundaries(out);
    return out;
}

} // namespace shadelab::reference
