// SPDX-License-Identifier: BSD-3-Clause
#include "read_ahead.hpp"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace lib3dsc::openmesh {

namespace {

// The meshes of a read on another thread, handed over in file order: the
// parse overlaps OpenMesh building the mesh (most of the time), whose
// importer is only called from the reader's own thread.
class MeshQueue {
public:
    struct Item {
        Mesh mesh;
        MaterialColours colours;       // when the mesh ended
        uint64_t done = 0, total = 0;  // progress when the mesh ended
    };

    struct Abandoned {};

    // The reading thread's on_mesh: waits while the queue is full; throws
    // Abandoned, which ends the read, once the consumer has failed.
    void push(Mesh& mesh, MaterialColours colours)
    {
        std::unique_lock<std::mutex> lock(lock_);
        changed_.wait(lock, [this] { return items_.size() < capacity || abandoned_; });
        if (abandoned_)
            throw Abandoned{};
        items_.push_back(Item{std::move(mesh), std::move(colours), done_, total_});
        changed_.notify_all();
    }

    void progress(uint64_t done, uint64_t total)
    {
        std::lock_guard<std::mutex> lock(lock_);
        done_ = done;
        total_ = total;
    }

    void finish()
    {
        std::lock_guard<std::mutex> lock(lock_);
        finished_ = true;
        changed_.notify_all();
    }

    // The next mesh, or false once the read has finished and none is left.
    bool pop(Item& out)
    {
        std::unique_lock<std::mutex> lock(lock_);
        changed_.wait(lock, [this] { return !items_.empty() || finished_; });
        if (items_.empty())
            return false;
        out = std::move(items_.front());
        items_.pop_front();
        changed_.notify_all();
        return true;
    }

    // The consumer has failed: the read ends at its next mesh.
    void abandon()
    {
        std::lock_guard<std::mutex> lock(lock_);
        abandoned_ = true;
        items_.clear();
        changed_.notify_all();
    }

private:
    static constexpr size_t capacity = 4;
    std::mutex lock_;
    std::condition_variable changed_;
    std::deque<Item> items_;
    uint64_t done_ = 0, total_ = 0;
    bool finished_ = false, abandoned_ = false;
};

}  // namespace

ReadResult read_ahead(const ReadFn& read, Scene& scene, ReadOptions ro, MeshSink& sink)
{
    MeshQueue queue;
    ReadResult result;
    std::exception_ptr failed;
    ro.on_mesh = [&queue, &scene, &sink](Mesh& mesh) {
        queue.push(mesh, sink.wants_colours() ? material_colours(scene) : MaterialColours());
    };
    ro.on_progress = [&queue](uint64_t done, uint64_t total) { queue.progress(done, total); };
    std::thread reader([&] {
        try {
            result = read(scene, ro);
        } catch (...) {
            failed = std::current_exception();
        }
        queue.finish();
    });
    try {
        MeshQueue::Item item;
        while (queue.pop(item)) {
            sink.progress(item.done, item.total);
            sink.add(item.mesh, item.colours);
        }
    } catch (...) {
        queue.abandon();
        reader.join();
        throw;
    }
    reader.join();
    if (failed)
        std::rethrow_exception(failed);
    return result;
}

}  // namespace lib3dsc::openmesh
