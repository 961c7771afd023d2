// C calling a routine written in NASM (docs/examples/add3.asm): the two files make one
// program, `p5sim run docs/examples/outer.c docs/examples/add3.asm`.
int add3(int x);
int result;

void start(void) { result = add3(4); }
