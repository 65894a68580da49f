#include "png_writer.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "render_error.hpp"

namespace impulse {

void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height) {
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!file) throw RenderError("cannot write " + path + ": " + std::strerror(errno));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw RenderError("libpng cannot start writing " + path);
    }
    std::vector<png_bytep> rows(height);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw RenderError("libpng failed writing " + path + " (disk full?)");
    }
    png_init_io(png, file.get());
    // Level 1 and no filter: a few times faster than the defaults, files about 1.5x larger.
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    for (int y = 0; y < height; ++y) rows[y] = const_cast<png_bytep>(rgb + std::size_t(y) * width * 3);
    png_write_info(png, info);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(file.get()) != 0) throw RenderError("cannot write " + path + ": " + std::strerror(errno));
}

FrameWriter::FrameWriter(int width, int height, std::size_t depth)
    : width_(width), height_(height), depth_(depth), worker_([this] { run(); }) {}

FrameWriter::~FrameWriter() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
}

void FrameWriter::push(const std::string& path, std::vector<std::uint8_t>& rgb) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < depth_ || !error_.empty(); });
    if (!error_.empty()) throw RenderError(error_);
    std::vector<std::uint8_t> buffer;
    if (!spare_.empty()) buffer = std::move(spare_.back()), spare_.pop_back();
    buffer.swap(rgb);  // the caller gets a recycled buffer back
    queue_.emplace_back(path, std::move(buffer));
    changed_.notify_all();
}

void FrameWriter::finish() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || !error_.empty(); });
    if (!error_.empty()) throw RenderError(error_);
}

void FrameWriter::run() {
    for (;;) {
        std::pair<std::string, std::vector<std::uint8_t>> job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [&] { return !queue_.empty() || stop_; });
            if (queue_.empty()) return;
            job = std::move(queue_.front());
            queue_.pop_front();
            busy_ = true;
        }
        std::string failure;
        try {
            writePng(job.first, job.second.data(), width_, height_);
        } catch (const std::exception& e) {  // nothing may escape the thread
            failure = e.what();
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            busy_ = false;
            if (!failure.empty() && error_.empty()) error_ = failure;
            spare_.push_back(std::move(job.second));
        }
        changed_.notify_all();
    }
}

}  // namespace impulse
