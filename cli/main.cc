#include <iostream>
int main() { std::cout << "robocert\n"; }
