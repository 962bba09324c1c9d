// Shader storage buffers with direct state access: float data in, float data out, bit-exact.
#pragma once

#include <epoxy/gl.h>

#include <span>
#include <vector>

namespace pbrcheck::gpu {

class StorageBuffer {
 public:
  StorageBuffer() = default;
  explicit StorageBuffer(size_t bytes, const void* data = nullptr) : bytes_(bytes) {
    glCreateBuffers(1, &id_);
    glNamedBufferStorage(id_, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_STORAGE_BIT);
  }
  template <class T>
  static StorageBuffer from(std::span<const T> items) {
    return StorageBuffer(items.size_bytes(), items.data());
  }
  ~StorageBuffer() {
    if (id_) glDeleteBuffers(1, &id_);
  }
  StorageBuffer(StorageBuffer&& o) noexcept : id_(o.id_), bytes_(o.bytes_) { o.id_ = 0; }
  StorageBuffer& operator=(StorageBuffer&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(bytes_, o.bytes_);
    return *this;
  }
  StorageBuffer(const StorageBuffer&) = delete;
  StorageBuffer& operator=(const StorageBuffer&) = delete;

  void bindBase(GLuint binding) const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, id_); }
  void upload(const void* data, size_t bytes) {
    glNamedBufferSubData(id_, 0, static_cast<GLsizeiptr>(bytes), data);
  }
  // Into memory the caller keeps: a fresh vector per read pays its page faults every time.
  void readInto(void* data, size_t bytes) const {
    glGetNamedBufferSubData(id_, 0, static_cast<GLsizeiptr>(bytes), data);
  }
  template <class T>
  std::vector<T> read(size_t count) const {
    std::vector<T> out(count);
    glGetNamedBufferSubData(id_, 0, static_cast<GLsizeiptr>(count * sizeof(T)), out.data());
    return out;
  }
  GLuint id() const { return id_; }
  size_t bytes() const { return bytes_; }

 private:
  GLuint id_ = 0;
  size_t bytes_ = 0;
};

// A texture-buffer view of a buffer (texelFetch on a samplerBuffer reads it): the same memory,
// read through the texture path.
class TextureBufferView {
 public:
  TextureBufferView() = default;
  TextureBufferView(const StorageBuffer& buffer, GLenum format) {
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &id_);
    glTextureBuffer(id_, format, buffer.id());
  }
  ~TextureBufferView() {
    if (id_) glDeleteTextures(1, &id_);
  }
  TextureBufferView(TextureBufferView&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  TextureBufferView& operator=(TextureBufferView&& o) noexcept {
    std::swap(id_, o.id_);
    return *this;
  }
  TextureBufferView(const TextureBufferView&) = delete;
  TextureBufferView& operator=(const TextureBufferView&) = delete;

  void bindUnit(GLuint unit) const { glBindTextureUnit(unit, id_); }

 private:
  GLuint id_ = 0;
};

}  // namespace pbrcheck::gpu
