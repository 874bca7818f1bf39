# expect: status=2 message=nest more than 64 levels deep
# Lists nested 70 deep: no scenario value nests so; refused before any reader walks it.
name: deep
driver: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
