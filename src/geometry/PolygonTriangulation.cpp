// SPDX-License-Identifier: MIT
// Ear clipping on the best-fit plane (see PolygonTriangulation.h).

#include "geometry/PolygonTriangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace shadelab::geometry {
namespace {

using Point = glm::dvec2;

// Twice the signed area of (a, b, c): positive when the corner at b turns the polygon's way.
double turn(const Point& a, const Point& b, const Point& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Newell's normal: the sum of the edges' contributions, twice the polygon's area vector.
glm::dvec3 newellNormal(std::span<const glm::vec3> corners) {
    glm::dvec3 n(0.0);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 p(corners[i]);
        const glm::dvec3 q(corners[(i + 1) % corners.size()]);
        n += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x),
                        (p.x - q.x) * (p.y + q.y));
    }
    return n;
}

// The corners in a frame (u, v) of the plane with u x v along the normal, so the polygon runs
// counter-clockwise there.
std::vector<Point> project(std::span<const glm::vec3> corners, const glm::dvec3& normal) {
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 axis = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(n, axis));
    const glm::dvec3 v = glm::cross(n, u);
    const glm::dvec3 origin(corners[0]);
    std::vector<Point> points;
    points.reserve(corners.size());
    for (const glm::vec3& c : corners) {
        const glm::dvec3 d = glm::dvec3(c) - origin;
        points.emplace_back(glm::dot(d, u), glm::dot(d, v));
    }
    return points;
}

// The reflex (and straight) corners in a uniform grid over their bounding box, about one a
// cell, so an ear test visits the few near its triangle. A corner leaves the grid when it is
// clipped or turns convex (which never turns back), so a polygon whose reflex corners are gone
// tests its ears in constant time.
class ReflexGrid {
public:
    ReflexGrid(const std::vector<Point>& points, const std::vector<std::uint32_t>& members)
        : slot_(points.size(), none), count_(members.size()) {
        if (members.empty()) {
            return;
        }
        low_ = high_ = points[members[0]];
        for (const std::uint32_t i : members) {
            low_ = glm::min(low_, points[i]);
            high_ = glm::max(high_, points[i]);
        }
        // About one member a cell, the cells as square as the box allows: reflex corners all
        // on one line (a comb's) get a row of cells, not a square grid of mostly empty ones.
        const Point extent = glm::max(high_ - low_, Point(1e-300));
        const double count = static_cast<double>(members.size());
        const double across = std::clamp(std::sqrt(count * extent.x / extent.y), 1.0, count);
        cells_[0] = static_cast<std::size_t>(std::ceil(across));
        cells_[1] = static_cast<std::size_t>(std::ceil(std::clamp(count / across, 1.0, count)));
        scale_ = Point(static_cast<double>(cells_[0]), static_cast<double>(cells_[1])) / extent;
        start_.assign(cells_[0] * cells_[1] + 1, 0);
        for (const std::uint32_t i : members) {
            ++start_[cellOf(points[i]) + 1];
        }
        for (std::size_t c = 1; c < start_.size(); ++c) {
            start_[c] += start_[c - 1];
        }
        items_.resize(members.size());
        end_.assign(start_.begin(), start_.end() - 1);
        cell_.resize(points.size());
        for (const std::uint32_t i : members) {
            const std::size_t cell = cellOf(points[i]);
            cell_[i] = static_cast<std::uint32_t>(cell);
            slot_[i] = end_[cell];
            items_[end_[cell]++] = i;
        }
    }

    void erase(std::uint32_t i) {
        if (slot_[i] == none) {
            return;
        }
        const std::uint32_t last = items_[--end_[cell_[i]]];
        items_[slot_[i]] = last;
        slot_[last] = slot_[i];
        slot_[i] = none;
        --count_;
    }

    // Calls visit(i) for each member whose cell meets the box [low, high]; stops when it
    // returns false. Counts every cell and member visited into `work`.
    template <typename Visit>
    bool each(const Point& low, const Point& high, std::size_t& work, Visit visit) const {
        if (count_ == 0 || high.x < low_.x || high.y < low_.y || low.x > high_.x ||
            low.y > high_.y) {
            return true;
        }
        const std::size_t x0 = axisCell(low.x, 0), x1 = axisCell(high.x, 0);
        const std::size_t y0 = axisCell(low.y, 1), y1 = axisCell(high.y, 1);
        for (std::size_t y = y0; y <= y1; ++y) {
            for (std::size_t x = x0; x <= x1; ++x) {
                const std::size_t cell = y * cells_[0] + x;
                ++work;
                for (std::uint32_t k = start_[cell]; k < end_[cell]; ++k) {
                    ++work;
                    if (!visit(items_[k])) {
                        return false;
                    }
                }
            }
        }
        return true;
    }

private:
    static constexpr std::uint32_t none = UINT32_MAX;

    std::size_t axisCell(double value, int axis) const {
        const double t = (value - low_[axis]) * scale_[axis];
        return static_cast<std::size_t>(
            std::clamp(t, 0.0, static_cast<double>(cells_[static_cast<std::size_t>(axis)] - 1)));
    }
    std::size_t cellOf(const Point& p) const {
        return axisCell(p.y, 1) * cells_[0] + axisCell(p.x, 0);
    }

    Point low_{0.0}, high_{0.0}, scale_{1.0};
    std::size_t cells_[2] = {1, 1};
    std::vector<std::uint32_t> start_, end_, items_, cell_, slot_;
    std::size_t count_ = 0;
};

class EarClipper {
public:
    EarClipper(std::vector<Point> points, std::size_t workLeft)
        : points_(std::move(points)), next_(points_.size()), prev_(points_.size()),
          removed_(points_.size(), 0),
          grid_(points_, workLeft > 0 ? reflexCorners() : std::vector<std::uint32_t>()) {
        const auto n = static_cast<std::uint32_t>(points_.size());
        for (std::uint32_t i = 0; i < n; ++i) {
            next_[i] = (i + 1) % n;
            prev_[i] = (i + n - 1) % n;
        }
        // Linear in n: a hostile polygon cannot buy quadratic time (a 65 536-corner star
        // needs about 130 a corner, docs/security.md), nor a file more than its budget.
        workLimit_ = std::min(256 * points_.size() + 4096, workLeft);
    }

    std::size_t work() const { return work_; }

    PolygonTriangles run() {
        PolygonTriangles out;
        out.corners.reserve(3 * (points_.size() - 2));
        std::size_t remaining = points_.size();
        std::uint32_t at = 0;
        std::size_t sinceClip = 0;
        int stage = 0; // 0: true ears, 1: any convex corner, 2: any corner
        while (remaining > 3) {
            const std::uint32_t a = prev_[at], c = next_[at];
            const double t = turn(points_[a], points_[at], points_[c]);
            ++work_;
            if (t == 0.0) {
                remove(at); // straight or a spike: no area is lost
                --remaining;
                at = c;
                sinceClip = 0;
                continue;
            }
            // Past the ear tests' allowance, convex corners are clipped (each visit counts,
            // so a round that finds none is paid for too), and past as much again, any.
            if ((stage == 0 && work_ > workLimit_) ||
                (stage == 1 && work_ > workLimit_ + 4 * points_.size())) {
                ++stage;
                out.exact = false;
            }
            const bool clip = stage == 0 ? t > 0.0 && isEar(a, at, c) : stage == 1 ? t > 0.0 : true;
            if (clip) {
                out.corners.insert(out.corners.end(), {a, at, c});
                remove(at);
                leaveGridIfConvex(a);
                leaveGridIfConvex(c);
                --remaining;
                at = next_[c]; // skipping one corner makes fewer slivers
                sinceClip = 0;
                continue;
            }
            at = c;
            if (++sinceClip > remaining) { // a full round without an ear: not simple
                stage = std::min(stage + 1, 2);
                out.exact = false;
                sinceClip = 0;
            }
        }
        const std::uint32_t a = prev_[at], c = next_[at];
        if (turn(points_[a], points_[at], points_[c]) != 0.0) {
            out.corners.insert(out.corners.end(), {a, at, c});
        }
        return out;
    }

private:
    std::vector<std::uint32_t> reflexCorners() const {
        std::vector<std::uint32_t> reflex;
        const std::size_t n = points_.size();
        for (std::size_t i = 0; i < n; ++i) {
            if (turn(points_[(i + n - 1) % n], points_[i], points_[(i + 1) % n]) <= 0.0) {
                reflex.push_back(static_cast<std::uint32_t>(i));
            }
        }
        return reflex;
    }

    // No other remaining corner in the triangle (a, b, c) or on its edges; corners at the same
    // point as one of its own (a polygon that touches itself) do not count.
    bool isEar(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const Point &pa = points_[a], &pb = points_[b], &pc = points_[c];
        const Point low = glm::min(pa, glm::min(pb, pc));
        const Point high = glm::max(pa, glm::max(pb, pc));
        return grid_.each(low, high, work_, [&](std::uint32_t j) {
            if (removed_[j] || j == a || j == b || j == c) {
                return true;
            }
            const Point& p = points_[j];
            if (p == pa || p == pb || p == pc) {
                return true;
            }
            const bool inside =
                turn(pa, pb, p) >= 0.0 && turn(pb, pc, p) >= 0.0 && turn(pc, pa, p) >= 0.0;
            return !inside;
        });
    }

    void leaveGridIfConvex(std::uint32_t i) {
        if (turn(points_[prev_[i]], points_[i], points_[next_[i]]) > 0.0) {
            grid_.erase(i);
        }
    }

    void remove(std::uint32_t i) {
        grid_.erase(i);
        removed_[i] = 1;
        next_[prev_[i]] = next_[i];
        prev_[next_[i]] = prev_[i];
    }

    std::vector<Point> points_;
    std::vector<std::uint32_t> next_, prev_;
    std::vector<std::uint8_t> removed_;
    ReflexGrid grid_;
    std::size_t work_ = 0, workLimit_ = 0;
};

} // namespace

PolygonTriangles triangulatePolygon(std::span<const glm::vec3> corners) {
    std::size_t unlimited = SIZE_MAX;
    return triangulatePolygon(corners, unlimited);
}

PolygonTriangles triangulatePolygon(std::span<const glm::vec3> corners, std::size_t& workLeft) {
    PolygonTriangles out;
    const auto n = static_cast<std::uint32_t>(corners.size());
    if (n < 3) {
        return out;
    }
    const glm::dvec3 normal = newellNormal(corners);
    if (n == 3 || !(glm::length(normal) > 0.0) || !std::isfinite(glm::length(normal))) {
        // A triangle as it is; a polygon without area (or beyond double's range) as a fan,
        // whose triangles without area the loader drops.
        for (std::uint32_t i = 1; i + 1 < n; ++i) {
            out.corners.insert(out.corners.end(), {0u, i, i + 1});
        }
        return out;
    }
    EarClipper clipper(project(corners, normal), workLeft);
    PolygonTriangles result = clipper.run();
    // A polygon is charged only past two units a corner, what a convex one spends, so the
    // quads of a model of any size never use up the file's budget.
    const std::size_t free = 2 * corners.size();
    const std::size_t charged = clipper.work() > free ? clipper.work() - free : 0;
    workLeft -= std::min(workLeft, charged);
    return result;
}

} // namespace shadelab::geometry
