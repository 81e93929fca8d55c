// SPDX-License-Identifier: MIT
#include "scene/Transform.h"

#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace shadelab::scene {

glm::mat4 Translate::matrix(double) const {
    return glm::translate(glm::mat4(1.0f), offset_);
}
std::unique_ptr<TransformStep> Translate::clone() const {
    return std::make_unique<Translate>(*this);
}

Rotate::Rotate(const glm::vec3& axis, float degrees) : axis_(axis), degrees_(degrees) {
    if (glm::length(axis) == 0.0f) {
        throw std::invalid_argument("rotation axis must not be zero");
    }
}
glm::mat4 Rotate::matrix(double) const {
    return glm::rotate(glm::mat4(1.0f), glm::radians(degrees_), glm::normalize(axis_));
}
std::unique_ptr<TransformStep> Rotate::clone() const {
    return std::make_unique<Rotate>(*this);
}

glm::mat4 Scale::matrix(double) const {
    return glm::scale(glm::mat4(1.0f), factors_);
}
std::unique_ptr<TransformStep> Scale::clone() const {
    return std::make_unique<Scale>(*this);
}

std::unique_ptr<TransformStep> MatrixStep::clone() const {
    return std::make_unique<MatrixStep>(*this);
}

Spin::Spin(const glm::vec3& axis, float degreesPerSecond)
    : axis_(axis), degreesPerSecond_(degreesPerSecond) {
    if (glm::length(axis) == 0.0f) {
        throw std::invalid_argument("spin axis must not be zero");
    }
}
glm::mat4 Spin::matrix(double timeSeconds) const {
    const double degrees = static_cast<double>(degreesPerSecond_) * timeSeconds;
    return glm::rotate(glm::mat4(1.0f), static_cast<float>(glm::radians(degrees)),
                       glm::normalize(axis_));
}
std::unique_ptr<TransformStep> Spin::clone() const {
    return std::make_unique<Spin>(*this);
}

glm::mat4 FollowBezier::matrix(double timeSeconds) const {
    const double s = path_.parameterAt(timeSeconds);
    glm::mat4 m = align_ ? glm::mat4(glm::mat3(path_.frame(s))) : glm::mat4(1.0f);
    m[3] = glm::vec4(glm::vec3(path_.position(s)), 1.0f);
    return m;
}
std::unique_ptr<TransformStep> FollowBezier::clone() const {
    return std::make_unique<FollowBezier>(*this);
}

Transform::Transform(const Transform& other) {
    for (const auto& step : other.steps_) {
        steps_.push_back(step->clone());
    }
}
Transform& Transform::operator=(const Transform& other) {
    if (this != &other) {
        Transform copy(other);
        steps_ = std::move(copy.steps_);
    }
    return *this;
}
Transform& Transform::add(std::unique_ptr<TransformStep> step) {
    steps_.push_back(std::move(step));
    return *this;
}
glm::mat4 Transform::matrix(double timeSeconds) const {
    glm::mat4 m(1.0f);
    for (const auto& step : steps_) {
        m = m * step->matrix(timeSeconds);
    }
    return m;
}
bool Transform::isDynamic() const {
    for (const auto& step : steps_) {
        if (step->isDynamic()) {
            return true;
        }
    }
    return false;
}
std::unique_ptr<TransformStep> Transform::clone() const {
    return std::make_unique<Transform>(*this);
}

glm::mat3 normalMatrix(const glm::mat4& model) {
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

Transform::BezierPlacement Transform::bezier(double timeSeconds) const {
    BezierPlacement placement;
    for (const auto& step : steps_) {
        if (const auto* follow = dynamic_cast<const FollowBezier*>(step.get())) {
            placement.path = &follow->path();
            return placement;
        }
        placement.before = placement.before * step->matrix(timeSeconds);
    }
    return {};
}

} // namespace shadelab::scene
