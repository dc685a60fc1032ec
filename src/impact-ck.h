/* impact-ck.h - the Cash-Karp 5(4) tableau (Cash & Karp, ACM TOMS 16,
 * 1990, Table II), for the engine's steppers: impact-step.c's Cash-Karp
 * and impact-expo.c's exponential one, which is Cash-Karp on every state
 * but w.  Private to the engine. */
#ifndef MRLG_IMPACT_CK_H
#define MRLG_IMPACT_CK_H

#define C2	(1.0 / 5.0)
#define C3	0.3
#define C4	(3.0 / 5.0)
#define C6	(7.0 / 8.0)
#define A21	(1.0 / 5.0)
#define A31	(3.0 / 40.0)
#define A32	(9.0 / 40.0)
#define A41	0.3
#define A42	(-0.9)
#define A43	1.2
#define A51	(-11.0 / 54.0)
#define A52	2.5
#define A53	(-70.0 / 27.0)
#define A54	(35.0 / 27.0)
#define A61	(1631.0 / 55296.0)
#define A62	(175.0 / 512.0)
#define A63	(575.0 / 13824.0)
#define A64	(44275.0 / 110592.0)
#define A65	(253.0 / 4096.0)
#define B1	(37.0 / 378.0)		/* 5th order; b2 = b5 = 0 */
#define B3	(250.0 / 621.0)
#define B4	(125.0 / 594.0)
#define B6	(512.0 / 1771.0)
#define E1	(B1 - 2825.0 / 27648.0)	/* b - b^, b^ the 4th-order weights; e2 = 0 */
#define E3	(B3 - 18575.0 / 48384.0)
#define E4	(B4 - 13525.0 / 55296.0)
#define E5	(-277.0 / 14336.0)
#define E6	(B6 - 0.25)

#endif
