// PNG files from RGB frames: libpng at zlib level 1 with no row filter, the fastest encoder
// measured on these machines (8 ms at 1280x720, against 70 ms for stb_image_write's defaults).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace impulse {

// Writes one RGB image (rows top first). Throws RenderError naming the path on failure.
void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height);

// Encodes and writes frames on a worker thread while the caller renders the next ones. At most
// `depth` frames wait in the queue (the caller blocks beyond that), so memory stays flat however
// long the animation.
class FrameWriter {
public:
    FrameWriter(int width, int height, std::size_t depth = 3);
    ~FrameWriter();  // waits for the queue to drain

    // Takes the frame's pixels (the vector is swapped with a recycled buffer).
    void push(const std::string& path, std::vector<std::uint8_t>& rgb);
    // Waits until every pushed frame is written; rethrows the first error.
    void finish();

private:
    void run();
    int width_, height_;
    std::size_t depth_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::pair<std::string, std::vector<std::uint8_t>>> queue_;
    std::vector<std::vector<std::uint8_t>> spare_;
    bool busy_ = false, stop_ = false;
    std::string error_;
    std::thread worker_;
};

}  // namespace impulse
