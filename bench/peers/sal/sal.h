// File: bench/peers/sal/sal.h
// Purpose: the Microsoft source-annotation (SAL) macros DirectXMath and its SHMath use, defined away:
// they only guide static analysis, and DirectXMath includes <sal.h>, which Linux has not. Only the
// annotations those sources use (grep of Inc/ and SHMath/); an unknown one fails to compile.
#pragma once
#define _In_
#define _Out_
#define _Out_opt_
#define _Use_decl_annotations_
#define _In_reads_(n)
#define _In_reads_bytes_(n)
#define _Out_writes_(n)
#define _Out_writes_opt_(n)
#define _Out_writes_bytes_(n)
#define _Success_(expr)
#define _Analysis_assume_(expr)
