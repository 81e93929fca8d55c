// The shadow pass writes depth only; no colour attachment is bound.

void main() {}
