// Host memory imported as a Vulkan buffer (the window's shared-memory present path): a pointer
// off the device's alignment is refused by name, before Vulkan sees it (for the driver it is
// invalid usage, which the validation layer reports, not an error code), so the caller can copy
// through a mapped buffer instead; an aligned one imports and its copy lands in that memory.
#include <gtest/gtest.h>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include "gpu/context.h"
#include "gpu/host_import.h"

namespace {

TEST(HostImport, AnUnalignedPointerIsRefusedByNameWithNoValidationMessage) {
    tp3::ContextOptions o = tp3::contextOptionsFromEnvironment({});
    o.validate = true;
    o.externalMemoryHost = true;
    tp3::Context ctx;
    tp3::createContext(ctx, o);
    const VkDeviceSize alignment = tp3::hostImportAlignment(ctx);
    ASSERT_GT(alignment, 0u) << "lavapipe imports host memory (VK_EXT_external_memory_host)";
    void* memory = std::aligned_alloc(size_t(alignment), size_t(alignment) * 2);
    ASSERT_NE(memory, nullptr);
    std::string why;
    try {
        tp3::Buffer b = tp3::importHostBuffer(ctx, static_cast<char*>(memory) + 64, alignment);
        tp3::destroyBuffer(ctx, b);
    } catch (const std::runtime_error& e) {
        why = e.what();
    }
    EXPECT_NE(why.find("not aligned"), std::string::npos) << "got: '" << why << "'";
    tp3::Buffer aligned = tp3::importHostBuffer(ctx, memory, alignment);
    EXPECT_EQ(aligned.mapped, memory);
    tp3::destroyBuffer(ctx, aligned);
    const auto log = ctx.log;
    tp3::destroyContext(ctx);
    std::free(memory);
    EXPECT_EQ(log->errors.load(), 0);
    EXPECT_EQ(log->warnings.load(), 0);
}

}  // namespace
