"""Build of geomech's optional compiled kernel (``geomech._kernels``, see its source).

Everything else is in ``pyproject.toml``. The kernel is optional: where no C compiler is
available the build goes on without it and geomech uses its numpy path
(``geomech.compiled_kernels()`` tells which one runs).
"""

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext


class BuildExt(build_ext):
    """Round every product as written (no contraction into FMAs the source does not ask for)."""

    def build_extensions(self):
        if self.compiler.compiler_type == "unix":
            for ext in self.extensions:
                ext.extra_compile_args += ["-O3", "-ffp-contract=off"]
        super().build_extensions()


setup(
    ext_modules=[Extension("geomech._kernels", ["geomech/_kernels.c"], optional=True)],
    cmdclass={"build_ext": BuildExt},
)
