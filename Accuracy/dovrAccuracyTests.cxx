// Test driver of the accuracy tooling: dovrAccuracyTests NAME runs TestNAME.
#include <cstdio>
#include <cstring>

int TestImageMetrics();
int TestReferenceRenderer();

int main(int argc, char* argv[])
{
  struct Entry
  {
    const char* Name;
    int (*Run)();
  };
  const Entry tests[] = { { "ImageMetrics", TestImageMetrics },
    { "ReferenceRenderer", TestReferenceRenderer } };
  for (const Entry& t : tests)
  {
    if (argc > 1 && std::strcmp(argv[1], t.Name) == 0)
    {
      return t.Run();
    }
  }
  std::fprintf(stderr, "usage: %s ImageMetrics|ReferenceRenderer\n", argv[0]);
  return 2;
}
