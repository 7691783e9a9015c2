// The startup benchmark's yardstick: the smallest C++ program that uses iostream, as a whole process.
#include <iostream>

int main() {
    std::cout << "hello\n";
    return 0;
}
