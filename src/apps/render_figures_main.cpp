int main() { return 0; }  // placeholder (issue 3)
