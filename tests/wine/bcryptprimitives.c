/* Test-only stand-in for bcryptprimitives.dll under wine 8.0, which lacks ProcessPrng. Rust's standard library
 * on Windows imports ProcessPrng to seed its hash maps; a real Windows (10 and later) ships it. This DLL is copied
 * next to the test executables by tests/wine/run.sh and is never packaged into the FMU.
 *
 * build: x86_64-w64-mingw32-gcc -shared -O2 -o bcryptprimitives.dll bcryptprimitives.c -ladvapi32
 */
#include <windows.h>

/* advapi32's RtlGenRandom, which wine implements. */
BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
