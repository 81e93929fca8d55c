// SPDX-License-Identifier: MIT
#pragma once
// Transform as a Composite (the lecture's pattern): a list of steps, each a small object that
// yields one matrix at time t. A Composite is itself a step, which gives hierarchies for free.
//
// Order: M = S1 * S2 * ... * Sn, so the last step acts first on the vertices, the same order
// as chained glm::translate / glm::rotate / glm::scale calls (SCENE_FORMAT.md).

#include <memory>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/BezierPath.h"

namespace shadelab::scene {

class TransformStep {
public:
    virtual ~TransformStep() = default;
    virtual glm::mat4 matrix(double timeSeconds) const = 0;
    virtual bool isDynamic() const { return false; } // true when the matrix changes with time
    virtual std::unique_ptr<TransformStep> clone() const = 0;
};

class Translate final : public TransformStep {
public:
    explicit Translate(const glm::vec3& offset) : offset_(offset) {}
    glm::mat4 matrix(double) const override;
    std::unique_ptr<TransformStep> clone() const override;

private:
    glm::vec3 offset_;
};

class Rotate final : public TransformStep {
public:
    // The axis need not be unit length but must not be zero.
    Rotate(const glm::vec3& axis, float degrees);
    glm::mat4 matrix(double) const override;
    std::unique_ptr<TransformStep> clone() const override;

private:
    glm::vec3 axis_;
    float degrees_;
};

class Scale final : public TransformStep {
public:
    explicit Scale(const glm::vec3& factors) : factors_(factors) {}
    glm::mat4 matrix(double) const override;
    std::unique_ptr<TransformStep> clone() const override;

private:
    glm::vec3 factors_;
};

// A fixed matrix, as a model file gives it (a glTF node's matrix or its T * R * S); not written
// in scene files, whose steps say what they do.
class MatrixStep final : public TransformStep {
public:
    explicit MatrixStep(const glm::mat4& matrix) : matrix_(matrix) {}
    glm::mat4 matrix(double) const override { return matrix_; }
    std::unique_ptr<TransformStep> clone() const override;

private:
    glm::mat4 matrix_;
};

// A rotation by degreesPerSecond * t: the lecture's dynamic step.
class Spin final : public TransformStep {
public:
    Spin(const glm::vec3& axis, float degreesPerSecond);
    glm::mat4 matrix(double timeSeconds) const override;
    bool isDynamic() const override { return true; }
    std::unique_ptr<TransformStep> clone() const override;

private:
    glm::vec3 axis_;
    float degreesPerSecond_;
};

// A translation to the point of a Bezier path at time t; with `align`, also the rotation that
// turns the object's +z along the path's tangent (BezierPath::frame).
class FollowBezier final : public TransformStep {
public:
    FollowBezier(BezierPath path, bool align) : path_(std::move(path)), align_(align) {}
    glm::mat4 matrix(double timeSeconds) const override;
    bool isDynamic() const override { return true; }
    std::unique_ptr<TransformStep> clone() const override;
    const BezierPath& path() const { return path_; }

private:
    BezierPath path_;
    bool align_;
};

class Transform final : public TransformStep {
public:
    Transform() = default;
    Transform(const Transform& other);
    Transform& operator=(const Transform& other);
    Transform(Transform&&) noexcept = default;
    Transform& operator=(Transform&&) noexcept = default;

    Transform& add(std::unique_ptr<TransformStep> step);
    template <typename Step, typename... Args> Transform& then(Args&&... args) {
        return add(std::make_unique<Step>(std::forward<Args>(args)...));
    }

    glm::mat4 matrix(double timeSeconds) const override;
    bool isDynamic() const override;
    std::unique_ptr<TransformStep> clone() const override;
    std::size_t size() const { return steps_.size(); }

    // The first bezier step, and the product of the steps before it at time t: the curve in
    // the object's parent space is `before` applied to the path's points (the viewer draws it).
    struct BezierPlacement {
        const BezierPath* path = nullptr;
        glm::mat4 before{1.0f};
    };
    BezierPlacement bezier(double timeSeconds) const;

private:
    std::vector<std::unique_ptr<TransformStep>> steps_;
};

// transpose(inverse(mat3(M))): the matrix that keeps normals perpendicular to surfaces under
// non-uniform scale. Under a mirroring M (negative determinant) it still maps outward normals
// to outward normals; only the triangles' winding flips, which is why flat shading turns its
// face normal to agree with the vertex normals (LIGHTING.md, Shading modes).
glm::mat3 normalMatrix(const glm::mat4& model);

} // namespace shadelab::scene
