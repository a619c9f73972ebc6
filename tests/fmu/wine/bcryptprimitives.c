/* TEST FIXTURE ONLY, never shipped in an FMU or in target/dist/.
 *
 * Rust's standard library for x86_64-pc-windows-gnu imports ProcessPrng from
 * bcryptprimitives.dll (present on Windows 10 and newer). Wine 8.0 (Debian 12) has no such DLL,
 * so a DLL that imports it does not load there. tests/python/test_platforms.py builds this stub
 * with MinGW-w64 and puts it beside the test executable: ProcessPrng forwards to
 * SystemFunction036 (RtlGenRandom) of advapi32, which Wine implements. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x7fffffff ? 0x7fffffff : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
