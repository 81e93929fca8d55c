#include "reference/ReferenceRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "lighting/Evaluate.h"
#include "scene/Transform.h"

namespace shadelab::reference {
namespace {

using glm::dvec3;

// One vertex as the GPU's vertex stage sees it, in world space and double precision.
struct WorldVertex {
    dvec3 position;
    dvec3 normal;  // normalize(normalMatrix * n), as the vertex shader writes it
    dvec3 tangent; // mat3(M) * t, not yet orthogonalised
};

struct Ray {
    dvec3 origin, direction;
};

struct LightingContext {
    const scene::Scene& scene;
    std::vector<scene::Light> lights;
    dvec3 eye;
    dvec3 ambient;
};

// LIGHTING.md's C at world point P, unclamped.
dvec3 shadeAt(const LightingContext& ctx, const lighting::Material& material, const dvec3& P,
              const dvec3& N, const dvec3& tangent) {
    const lighting::SurfacePoint point =
        lighting::makeSurfacePoint(N, tangent, glm::normalize(ctx.eye - P));
    std::vector<lighting::LightSample> samples;
    samples.reserve(ctx.lights.size());
    for (const scene::Light& light : ctx.lights) {
        const dvec3 color(light.color);
        if (light.type == scene::LightType::Point) {
            const dvec3 toLight = dvec3(light.position) - P;
            const double d = glm::length(toLight);
            const dvec3 k(light.attenuation);
            samples.push_back({toLight / d, color / (k.x + k.y * d + k.z * d * d)});
        } else {
            samples.push_back({-glm::normalize(dvec3(light.direction)), color});
        }
    }
    return lighting::evaluate(material, point, samples, ctx.ambient);
}

// Möller-Trumbore. Returns the ray parameter and the barycentrics (b0, b1, b2) of the hit.
bool intersect(const Ray& ray, const dvec3& p0, const dvec3& p1, const dvec3& p2, double& t,
               dvec3& barycentric) {
    const dvec3 e1 = p1 - p0, e2 = p2 - p0;
    const dvec3 q = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-300) {
        return false;
    }
    const double inverse = 1.0 / det;
    const dvec3 s = ray.origin - p0;
    const double u = glm::dot(s, q) * inverse;
    if (u < 0.0 || u > 1.0) {
        return false;
    }
    const dvec3 r = glm::cross(s, e1);
    const double v = glm::dot(ray.direction, r) * inverse;
    if (v < 0.0 || u + v > 1.0) {
        return false;
    }
    t = glm::dot(e2, r) * inverse;
    barycentric = {1.0 - u - v, u, v};
    return t > 0.0;
}

struct PixelHit {
    double t = std::numeric_limits<double>::infinity();
    int object = -1;
    std::size_t triangle = 0; // index of the first of its three indices
    dvec3 barycentric{0.0};
};

} // namespace

ReferenceImage renderReference(const scene::Scene& scene, scene::ImageSize size,
                               double timeSeconds) {
    const int width = size.width, height = size.height;
    const scene::CameraState camera = scene::computeCameraState(scene.camera.desc(), size.aspectRatio());
    const glm::dmat4 viewProjection = glm::dmat4(camera.projection) * glm::dmat4(camera.view);
    const glm::dmat4 inverseViewProjection = glm::inverse(viewProjection);
    const LightingContext ctx{scene, scene.lights.lights(), dvec3(camera.eye),
                              dvec3(scene.lights.ambient())};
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
        const glm::dmat4 model(object.transform.matrix(timeSeconds));
        const glm::dmat3 normalMatrix(scene::normalMatrix(object.transform.matrix(timeSeconds)));
        for (const geometry::Vertex& v : object.mesh->vertices) {
            worldVertices[o].push_back({dvec3(model * glm::dvec4(dvec3(v.position), 1.0)),
                                        glm::normalize(normalMatrix * dvec3(v.normal)),
                                        glm::dmat3(model) * dvec3(v.tangent)});
        }
    }

    // Visibility: for each triangle, test the rays of the pixels its projection covers.
    std::vector<PixelHit> hits(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const auto& indices = scene.objects[o].mesh->indices;
        const auto& verts = worldVertices[o];
        for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
            const dvec3& p0 = verts[indices[i]].position;
            const dvec3& p1 = verts[indices[i + 1]].position;
            const dvec3& p2 = verts[indices[i + 2]].position;
            double minX = width, maxX = 0, minY = height, maxY = 0;
            bool inFront = true;
            for (const dvec3* p : {&p0, &p1, &p2}) {
                const glm::dvec4 clip = viewProjection * glm::dvec4(*p, 1.0);
                if (clip.w <= 1e-9) {
                    inFront = false;
                    break;
                }
                const double sx = (clip.x / clip.w + 1.0) * 0.5 * width;
                const double sy = (1.0 - clip.y / clip.w) * 0.5 * height;
                minX = std::min(minX, sx);
                maxX = std::max(maxX, sx);
                minY = std::min(minY, sy);
                maxY = std::max(maxY, sy);
            }
            // A triangle reaching behind the eye: test every pixel rather than clip it.
            const int x0 = inFront ? std::max(0, static_cast<int>(std::floor(minX - 1))) : 0;
            const int x1 = inFront ? std::min(width - 1, static_cast<int>(std::ceil(maxX + 1))) : width - 1;
            const int y0 = inFront ? std::max(0, static_cast<int>(std::floor(minY - 1))) : 0;
            const int y1 = inFront ? std::min(height - 1, static_cast<int>(std::ceil(maxY + 1))) : height - 1;
            for (int y = y0; y <= y1; ++y) {
                for (int x = x0; x <= x1; ++x) {
                    const Ray ray = rayThrough(x + 0.5, y + 0.5);
                    double t = 0.0;
                    dvec3 barycentric;
                    PixelHit& hit = hits[static_cast<std::size_t>(y * width + x)];
                    if (intersect(ray, p0, p1, p2, t, barycentric) && t < hit.t) {
                        hit = {t, static_cast<int>(o), i, barycentric};
                    }
                }
            }
        }
    }

    // Shading, once per pixel for Phong; per vertex or per face for the others.
    ReferenceImage out{io::Image(width, height), std::vector<int>(hits.size(), -1)};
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
                out.image.set(x, y, quantise(background));
                continue;
            }
            const scene::Object& object = scene.objects[static_cast<std::size_t>(hit.object)];
            const auto& indices = object.mesh->indices;
            const auto& verts = worldVertices[static_cast<std::size_t>(hit.object)];
            const WorldVertex* v[3] = {&verts[indices[hit.triangle]],
                                       &verts[indices[hit.triangle + 1]],
                                       &verts[indices[hit.triangle + 2]]};
            const dvec3& b = hit.barycentric;
            dvec3 color;
            switch (object.material.shading) {
            case lighting::Shading::Phong: {
                const dvec3 P = b[0] * v[0]->position + b[1] * v[1]->position + b[2] * v[2]->position;
                const dvec3 N = glm::normalize(b[0] * v[0]->normal + b[1] * v[1]->normal +
                                               b[2] * v[2]->normal);
                const dvec3 T = b[0] * v[0]->tangent + b[1] * v[1]->tangent + b[2] * v[2]->tangent;
                color = glm::clamp(shadeAt(ctx, object.material, P, N, T), 0.0, 1.0);
                break;
            }
            case lighting::Shading::Gouraud: {
                color = dvec3(0.0);
                for (int k = 0; k < 3; ++k) {
                    color += b[k] * glm::clamp(shadeAt(ctx, object.material, v[k]->position,
                                                       v[k]->normal, v[k]->tangent),
                                               0.0, 1.0);
                }
                break;
            }
            case lighting::Shading::Flat: {
                dvec3 face = glm::normalize(glm::cross(v[1]->position - v[0]->position,
                                                       v[2]->position - v[0]->position));
                if (glm::dot(face, v[0]->normal + v[1]->normal + v[2]->normal) < 0.0) {
                    face = -face;
                }
                const dvec3 centroid = (v[0]->position + v[1]->position + v[2]->position) / 3.0;
                const dvec3 tangent = (v[0]->tangent + v[1]->tangent + v[2]->tangent) / 3.0;
                color = glm::clamp(shadeAt(ctx, object.material, centroid, face, tangent), 0.0, 1.0);
                break;
            }
            }
            out.image.set(x, y, quantise(lighting::toDisplay(color, srgb)));
            out.objectIds[static_cast<std::size_t>(y * width + x)] = hit.object;
        }
    }
    return out;
}

} // namespace shadelab::reference
