"""Tests of the Python package magmpc_link (run by ctest: python_link and python_link_qemu).

Environment (ctest sets it): PYTHONPATH with the assembled package (build/python), MAGMPC_LINK_CLI (the C++
magmpc-link, the byte-for-byte counterpart), MAGMPC_FIRMWARE_ELF (the board, for the QEMU tests)."""

import os
import shutil

import pytest


def pytest_configure(config):
    config.addinivalue_line("markers", "qemu: the firmware in QEMU over a pseudo-terminal")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("MAGMPC_LINK_CLI") or shutil.which("magmpc-link")
    if not path or not os.path.exists(path):
        pytest.fail("MAGMPC_LINK_CLI is not set to the C++ magmpc-link (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def firmware_elf():
    path = os.environ.get("MAGMPC_FIRMWARE_ELF")
    if not path:
        pytest.skip("no firmware ELF (configured with MAGMPC_ENABLE_CROSS=OFF)")
    if not os.path.exists(path):
        pytest.fail(f"MAGMPC_FIRMWARE_ELF={path} does not exist")
    return path
