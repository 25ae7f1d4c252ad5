# The Python package assignment1 (src/assignment1), installed by catkin_python_setup(); the
# other folders of src/ are C++. Not for running by hand: catkin calls it.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["assignment1"], package_dir={"": "src"}))
