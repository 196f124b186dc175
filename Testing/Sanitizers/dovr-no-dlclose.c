/* Sanitized test runs only (scripts/run-sanitized-tests.sh LD_PRELOADs it into
 * ctest and everything ctest starts; never linked into the project's targets).
 *
 * dlclose() becomes a no-op, so every library stays mapped until the process
 * exits. Why: when a test closes its X display, Mesa's GLX dlclose()s the DRI
 * driver (swrast_dri.so, llvmpipe). Its globals are unmapped with it, so the
 * blocks only they pointed to look leaked to LeakSanitizer's check at exit, and
 * the allocation stacks point into an unmapped range that no suppression can
 * name. Seen on Debian bookworm, Mesa 22.3.6: "Indirect leak of 56 byte(s)"
 * twice, frame #1 unsymbolizable, in every test that opens a render window;
 * with the driver kept mapped the same tests report no leak at all. Keeping
 * libraries loaded is the workaround the sanitizer authors point to
 * (https://github.com/google/sanitizers/issues/89). Our code calls no dlclose.
 */
int dlclose(void *handle);

int dlclose(void *handle)
{
  (void)handle;
  return 0;
}
