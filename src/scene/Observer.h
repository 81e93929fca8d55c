// SPDX-License-Identifier: MIT
#pragma once
// Observer, as the lecture builds it: a subject notifies its observers with a *value*.
//
// subscribe() returns a Subscription token. Destroying the token unsubscribes, so an observer
// that goes away can never be called through a dangling pointer, and a subject that goes away
// first leaves every token harmlessly empty.

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace shadelab::scene {

class Subscription {
public:
    Subscription() = default;
    // `subject` is the subject's lifetime: the token is active only while both live.
    Subscription(std::weak_ptr<void> subject, std::function<void()> cancel)
        : subject_(std::move(subject)), cancel_(std::move(cancel)) {}
    Subscription(const Subscription&) = delete;
    Subscription& operator=(const Subscription&) = delete;
    Subscription(Subscription&& other) noexcept
        : subject_(std::move(other.subject_)), cancel_(std::exchange(other.cancel_, {})) {}
    Subscription& operator=(Subscription&& other) noexcept {
        if (this != &other) {
            reset();
            subject_ = std::move(other.subject_);
            cancel_ = std::exchange(other.cancel_, {});
        }
        return *this;
    }
    ~Subscription() { reset(); }

    void reset() {
        if (cancel_) {
            std::exchange(cancel_, {})();
        }
    }
    // False once reset, or once the subject is gone (so a new subject at the same address
    // can never be mistaken for the old one).
    bool isActive() const { return cancel_ && !subject_.expired(); }

private:
    std::weak_ptr<void> subject_;
    std::function<void()> cancel_;
};

template <typename State> class Subject {
public:
    using Observer = std::function<void(const State&)>;

    Subject() = default;
    // A subject is owned by exactly one camera or light set; copying it would copy observers.
    Subject(const Subject&) = delete;
    Subject& operator=(const Subject&) = delete;
    Subject(Subject&&) noexcept = default;
    Subject& operator=(Subject&&) noexcept = default;

    // The observer is called once at once with `current`, so it never starts stale.
    [[nodiscard]] Subscription subscribe(Observer observer, const State& current) {
        if (!observers_) {
            observers_ = std::make_shared<List>(); // a moved-from subject starts afresh
        }
        observer(current);
        const std::uint64_t id = observers_->nextId++;
        observers_->entries.emplace_back(id, std::move(observer));
        std::weak_ptr<List> weak = observers_;
        return Subscription(observers_, [weak, id] {
            if (auto list = weak.lock()) {
                std::erase_if(list->entries, [id](const auto& e) { return e.first == id; });
            }
        });
    }

    void notify(const State& state) const {
        if (!observers_) {
            return; // moved from: its observers went with the move
        }
        for (const auto& [id, observer] : observers_->entries) {
            observer(state);
        }
    }

    std::size_t observerCount() const { return observers_ ? observers_->entries.size() : 0; }

private:
    struct List {
        std::uint64_t nextId = 0;
        std::vector<std::pair<std::uint64_t, Observer>> entries;
    };
    // Shared so a token can tell, through a weak_ptr, whether the subject still exists.
    std::shared_ptr<List> observers_ = std::make_shared<List>();
};

} // namespace shadelab::scene
