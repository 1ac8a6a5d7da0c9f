#pragma once
// Image pipelines allocate and free many large buffers. glibc returns blocks above its mmap
// threshold to the kernel on free, so the next buffer is faulted in again page by page; on a
// virtual machine that costs more than the image processing itself. Keeping freed memory in the
// heap lets later buffers reuse pages that are already mapped.
namespace rootdem::workflow {

void reuse_freed_memory();

}  // namespace rootdem::workflow
