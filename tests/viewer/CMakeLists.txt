# viewer tests: being written
