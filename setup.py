# Lets catkin put src/prismbot (the Python package) on the workspace's path.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=["prismbot", "prismbot.bags", "prismbot.fitting", "prismbot.plant", "prismbot.fleet",
              "prismbot.experiments", "prismbot.bench", "prismbot.design", "prismbot.rig"],
    package_dir={"": "src"}))
