%YAML:1.3
 YM:1
.[
-[