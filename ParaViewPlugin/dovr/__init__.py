"""Stand-in for the Python package dovr inside the ParaView plugin.

DirectionalOcclusionPlugin embeds this file (paraview_add_plugin's
PYTHON_MODULES), so after LoadPlugin `import dovr` works in pvpython and
pvbatch without PYTHONPATH. ParaView's importer (servermanager's
ParaViewMetaPathFinder, last on sys.meta_path) offers it only when no dovr is
found on sys.path. It looks up the loaded plugin's file, reads
dovr-python-path.txt beside it (the folder holding the real package, relative
to the plugin's folder; CMake writes it in the build and the install trees),
puts that folder on sys.path and loads the real package in its place, so
`dovr` is the same module either way.
"""

import importlib.util
import os
import sys

_PLUGIN = "DirectionalOcclusionPlugin"


def _python_folder():
    from paraview.modules.vtkRemotingCore import vtkPVPluginTracker

    tracker = vtkPVPluginTracker.GetInstance()
    for i in range(tracker.GetNumberOfPlugins()):
        if tracker.GetPluginName(i) == _PLUGIN and tracker.GetPluginLoaded(i):
            plugin_dir = os.path.dirname(os.path.abspath(tracker.GetPluginFileName(i)))
            marker = os.path.join(plugin_dir, "dovr-python-path.txt")
            try:
                with open(marker) as f:
                    relative = f.read().strip()
            except OSError as e:
                raise ImportError("dovr: cannot read %s: %s" % (marker, e)) from None
            return os.path.normpath(os.path.join(plugin_dir, relative))
    raise ImportError("dovr: %s is not loaded" % _PLUGIN)


def _load_package():
    folder = _python_folder()
    init = os.path.join(folder, "dovr", "__init__.py")
    if not os.path.isfile(init):
        raise ImportError("dovr: no package at %s (from %s)" % (init, _PLUGIN))
    if folder not in sys.path:
        sys.path.append(folder)
    spec = importlib.util.spec_from_file_location(
        "dovr", init, submodule_search_locations=[os.path.dirname(init)]
    )
    package = importlib.util.module_from_spec(spec)
    # The import machinery returns what sys.modules holds once this runs.
    sys.modules["dovr"] = package
    spec.loader.exec_module(package)


_load_package()
