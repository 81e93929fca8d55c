# figure tests: being written
